// QA record -> token sequences and targets.
#include "model/net/examples.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace model {

std::vector<int> prompt_ids(const std::string& question, const Tokenizer& tok) {
  std::vector<int> ids{tok.bos_id()};
  const std::vector<int> words = tok.encode(question);
  const bool has_word = std::any_of(words.begin(), words.end(), [&](int id) {
    const std::string& w = tok.word(id);
    return w != "," && w != "(" && w != ")" && w != "?" && w != ".";
  });
  if (!has_word) throw std::invalid_argument("the question is empty (no words, only spaces or punctuation)");
  for (int id : words) ids.push_back(id);
  ids.push_back(tok.sep_id());
  return ids;
}

QuestionExample make_example(const QaRecord& r, const Scene* scene, const Tokenizer& tok, Variant variant) {
  QuestionExample ex;
  ex.qa_id = r.id;
  ex.task = r.task;
  try {
    ex.input = prompt_ids(r.question, tok);
  } catch (const std::exception& e) {  // unknown words, or no words at all
    throw std::runtime_error("QA record " + r.id + ": field 'question': " + e.what());
  }
  ex.prompt_len = static_cast<int>(ex.input.size());
  auto ans = tok.tokenize(r.answer);
  if (!ans.unknown.empty() || ans.ids.empty())
    throw std::runtime_error("QA record " + r.id + ": field 'answer': '" + r.answer +
                             "' is not a class, yes/no or <loc> answer");
  std::vector<int> a;
  for (int id : ans.ids) {
    if (tok.is_class(id)) ex.answer_class = tok.class_index_of(id);
    if (id == tok.loc_id()) {
      if (!r.target) throw std::runtime_error("QA record " + r.id + ": answer has <loc> but field 'target' is null");
      ex.grounded = true;
      ex.gt_xy = {static_cast<float>(r.target->xy[0]), static_cast<float>(r.target->xy[1])};
      if (variant == Variant::language_ce) {  // the LM writes the coordinate as two bin tokens
        a.push_back(tok.bin_id(r.target->xy[0]));
        a.push_back(tok.bin_id(r.target->xy[1]));
        continue;
      }
      ex.loc_pos = static_cast<int>(ex.input.size() + a.size());
    }
    a.push_back(id);
  }
  ex.target.assign(ex.input.size() - 1, -100);
  for (int id : a) {
    ex.target.push_back(id);
    ex.input.push_back(id);
  }
  ex.target.push_back(tok.eos_id());
  if (ex.grounded && scene && r.target) {
    for (const auto& b : scene->boxes)
      if (b.token == r.target->annotation_token) {
        ex.has_box = true;
        ex.box = {static_cast<float>(b.x), static_cast<float>(b.y), static_cast<float>(b.l), static_cast<float>(b.w),
                  static_cast<float>(b.yaw)};
        break;
      }
  }
  return ex;
}

bool is_positive(const QuestionExample& ex, float px, float py, float margin, float radius) {
  if (!ex.has_box) {
    float dx = px - ex.gt_xy[0], dy = py - ex.gt_xy[1];
    return dx * dx + dy * dy <= radius * radius;
  }
  const float dx = px - ex.box[0], dy = py - ex.box[1];
  const float c = std::cos(ex.box[4]), s = std::sin(ex.box[4]);
  const float along = dx * c + dy * s, across = -dx * s + dy * c;
  return std::fabs(along) <= ex.box[2] / 2 + margin && std::fabs(across) <= ex.box[3] / 2 + margin;
}

}  // namespace model
