// A QA record as a training / evaluation example: token ids of "<bos> question <sep> answer
// <eos>", next-token targets, where <loc> sits (h_loc), and the ground truth PRL needs.
// Torch-free.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "model/net/config.h"
#include "model/net/tokenizer.h"
#include "model/qa_record.h"
#include "model/scene.h"

namespace model {

// Where a <loc> readout should land: the object's centre and, where the scene has it, its box
// (P+ of L_con).
struct LocTarget {
  std::array<float, 2> xy{};
  bool has_box = false;
  Box box;  // where has_box
};

// A hop readout of the hop variants: a <loc> of the model's own output sequence, before the
// answer, that retrieves the reference (then the intermediate) object.
struct HopTarget {
  std::string role;  // "reference" | "intermediate"
  int pos = -1;      // index in input of the hop's <loc>; its hidden state queries PRL
  LocTarget where;
};

struct QuestionExample {
  std::string qa_id;
  Task task = Task::localization;
  std::vector<int> input;    // <bos> q_1..q_n <sep> a_1..a_k          (length T)
  std::vector<int> target;   // -100 .. -100 a_1 .. a_k <eos>            (length T, shifted)
  int prompt_len = 0;        // n + 2: tokens up to and including <sep>
  int loc_pos = -1;          // index in input where <loc> is fed; its hidden state is h_loc
  bool grounded = false;     // the answer holds a coordinate
  std::array<float, 2> gt_xy{};
  bool has_box = false;      // target box found in the scene (for P+ of L_con)
  Box box;
  int answer_class = -1;     // class index of the answer word, -1 where none
  // Hop variants, relational records: one readout per object the question names on the way to
  // the target, in order. The input is then "<bos> q <sep> <loc>_ref [<loc>_mid] answer".
  std::vector<HopTarget> hops;
};

// Throws std::runtime_error naming the record id for unknown words or a malformed answer.
// `scene` (may be null) supplies the target box by annotation token.
QuestionExample make_example(const QaRecord& r, const Scene* scene, const Tokenizer& tok, Variant variant);

// Ids of "<bos> question <sep>" for inference; throws UnknownWordsError, or
// std::invalid_argument for a question without words.
std::vector<int> prompt_ids(const std::string& question, const Tokenizer& tok);

// P+ membership: p inside the box enlarged by `margin` along each horizontal axis, or within
// `radius` of gt where the box is unknown.
bool is_positive(const LocTarget& t, float px, float py, float margin, float radius);
bool is_positive(const QuestionExample& ex, float px, float py, float margin, float radius);
// The answer's <loc> target of a grounded example.
LocTarget answer_target(const QuestionExample& ex);

}  // namespace model
