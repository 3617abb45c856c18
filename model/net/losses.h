// The training objective for one scan and its questions (docs/model.md):
// L = L_LM + lambda_PRL * (SmoothL1(p^, p_gt) + lambda_con * L_con); smooth_l1 regresses
// from h_loc instead; language_ce has only L_LM (coordinates are bin tokens).
#pragma once

#include <torch/torch.h>

#include <vector>

#include "model/net/examples.h"
#include "model/net/spatial_lm.h"

namespace model::net {

struct ScanLoss {
  torch::Tensor total;         // scalar
  double lm = 0, l1 = 0, con = 0;
  int questions = 0, grounded = 0;
  int answer_tokens_correct = 0, answer_tokens = 0;  // teacher-forced next-token accuracy
};

// Pads questions to one (Q,T) batch: ids with <pad>, targets with -100.
void pad_batch(const std::vector<const QuestionExample*>& qs, int pad_id, torch::Tensor& ids, torch::Tensor& targets);

// st: the scan's shared state; qs: its questions (grouped so the prefix is run once).
ScanLoss scan_loss(SpatialLm& model, ScanState& st, const std::vector<const QuestionExample*>& qs, int pad_id);

}  // namespace model::net
