// Per-scan loss: LM cross-entropy over answer tokens plus the variant's coordinate loss.
#include "model/net/losses.h"

namespace model::net {

void pad_batch(const std::vector<const QuestionExample*>& qs, int pad_id, torch::Tensor& ids, torch::Tensor& targets) {
  size_t T = 0;
  for (auto* q : qs) T = std::max(T, q->input.size());
  const int64_t Q = static_cast<int64_t>(qs.size());
  ids = torch::full({Q, static_cast<int64_t>(T)}, pad_id, torch::kLong);
  targets = torch::full({Q, static_cast<int64_t>(T)}, -100, torch::kLong);
  auto ia = ids.accessor<int64_t, 2>();
  auto ta = targets.accessor<int64_t, 2>();
  for (int64_t i = 0; i < Q; ++i)
    for (size_t t = 0; t < qs[i]->input.size(); ++t) {
      ia[i][t] = qs[i]->input[t];
      ta[i][t] = qs[i]->target[t];
    }
}

namespace {

// One supervised <loc> readout: the answer's, or a hop's (hop variants).
struct Readout {
  int64_t row = 0, col = 0;  // question, position of its <loc>
  LocTarget where;
};

// The proposal whose centre p_j is nearest to xy: the proposal a hop is taught to feed back.
int64_t nearest_proposal(const torch::Tensor& p, const std::array<float, 2>& xy) {
  auto d = (p.detach() - torch::tensor({xy[0], xy[1]}).view({1, 2})).pow(2).sum(1);
  return d.argmin().item<int64_t>();
}

// Hop variants, teacher-forced: the token after each hop's <loc> receives the feedback of the
// proposal nearest to the hop's object (at inference: the proposal the hop retrieved).
torch::Tensor hop_feedback_inputs(SpatialLm& model, const ScanState& st, const std::vector<const QuestionExample*>& qs,
                                  const torch::Tensor& ids) {
  std::vector<int64_t> rows, cols, js;
  for (size_t i = 0; i < qs.size(); ++i)
    for (const HopTarget& h : qs[i]->hops) {
      rows.push_back(static_cast<int64_t>(i));
      cols.push_back(h.pos + 1);
      js.push_back(nearest_proposal(st.props.p, h.where.xy));
    }
  if (rows.empty()) return {};
  auto fb = model->hop_feedback(st, torch::tensor(js));                              // (N,d)
  auto extra = torch::zeros({ids.size(0), ids.size(1), fb.size(1)}, fb.options());
  return extra.index_put({torch::tensor(rows), torch::tensor(cols)}, fb);
}

}  // namespace

ScanLoss scan_loss(SpatialLm& model, ScanState& st, const std::vector<const QuestionExample*>& qs, int pad_id) {
  const auto& cfg = model->cfg;
  ScanLoss out;
  out.questions = static_cast<int>(qs.size());
  torch::Tensor ids, targets;
  pad_batch(qs, pad_id, ids, targets);
  const torch::Tensor extra = variant_has_hops(cfg.variant) ? hop_feedback_inputs(model, st, qs, ids) : torch::Tensor();
  auto hidden = model->run_questions(st, ids, extra);           // (Q,T,d)
  auto logits = model->lm->logits(hidden);                      // (Q,T,V)
  auto flat_t = targets.reshape({-1});
  auto l_lm = torch::nn::functional::cross_entropy(
      logits.reshape({-1, logits.size(-1)}), flat_t,
      torch::nn::functional::CrossEntropyFuncOptions().ignore_index(-100));
  {
    torch::NoGradGuard ng;
    auto mask = flat_t != -100;
    auto pred = logits.reshape({-1, logits.size(-1)}).argmax(1);
    out.answer_tokens = static_cast<int>(mask.sum().item<int64_t>());
    out.answer_tokens_correct = static_cast<int>(((pred == flat_t) & mask).sum().item<int64_t>());
  }
  out.lm = l_lm.item<double>();
  out.total = l_lm;

  // Every <loc> readout: the answer's and, for the hop variants, each hop's.
  std::vector<Readout> reads;
  for (size_t i = 0; i < qs.size(); ++i)
    if (qs[i]->grounded && qs[i]->loc_pos >= 0) {
      ++out.grounded;
      reads.push_back({static_cast<int64_t>(i), qs[i]->loc_pos, answer_target(*qs[i])});
      for (const HopTarget& h : qs[i]->hops) reads.push_back({static_cast<int64_t>(i), h.pos, h.where});
    }
  if (reads.empty() || cfg.variant == Variant::language_ce) return out;
  std::vector<int64_t> rows, cols;
  std::vector<float> gt;
  for (const Readout& r : reads) {
    rows.push_back(r.row);
    cols.push_back(r.col);
    gt.insert(gt.end(), {r.where.xy[0], r.where.xy[1]});
  }
  auto h_loc = hidden.index({torch::tensor(rows), torch::tensor(cols)});  // (G,d)
  auto p_gt = torch::tensor(gt).view({-1, 2});                             // (G,2)
  if (cfg.variant == Variant::smooth_l1) {
    auto l1 = torch::nn::functional::smooth_l1_loss(model->regress(h_loc), p_gt);
    out.l1 = l1.item<double>();
    out.total = out.total + cfg.lambda_prl * l1;
    return out;
  }
  auto prl = model->prl->forward(h_loc, st.props, st.tokens.F, st.tokens.c);
  auto l1 = torch::nn::functional::smooth_l1_loss(prl.p_hat, p_gt);
  // P+: proposals whose centre p_j lies in the enlarged box of the readout's object.
  auto pc = st.props.p.detach().contiguous();
  auto pa = pc.accessor<float, 2>();
  auto pos = torch::zeros({static_cast<int64_t>(reads.size()), pc.size(0)}, torch::kBool);
  auto posa = pos.accessor<bool, 2>();
  for (size_t g = 0; g < reads.size(); ++g)
    for (int64_t j = 0; j < pc.size(0); ++j)
      posa[g][j] = is_positive(reads[g].where, pa[j][0], pa[j][1], cfg.pos_box_margin, cfg.pos_radius_no_box);
  torch::Tensor valid;
  auto con_rows = contrastive_loss(prl.s, pos, cfg.tau, &valid);
  auto con = valid.any().item<bool>() ? con_rows.masked_select(valid).mean() : torch::zeros({});
  out.l1 = l1.item<double>();
  out.con = con.item<double>();
  out.total = out.total + cfg.lambda_prl * (l1 + cfg.lambda_con * con);
  return out;
}

}  // namespace model::net
