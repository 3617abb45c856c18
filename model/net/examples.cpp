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

namespace {

// The object's centre, and its box found in the scene by annotation token.
LocTarget loc_target(const QaObject& o, const Scene* scene) {
  LocTarget t;
  t.xy = {static_cast<float>(o.xy[0]), static_cast<float>(o.xy[1])};
  if (scene)
    for (const auto& b : scene->boxes)
      if (b.token == o.annotation_token) {
        t.has_box = true;
        t.box = b;
        break;
      }
  return t;
}

}  // namespace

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
  // Hop readouts come first: the model grounds the reference (and the intermediate) before it
  // names the target. Only for answers that hold a coordinate.
  const bool grounded_answer = std::find(ans.ids.begin(), ans.ids.end(), tok.loc_id()) != ans.ids.end();
  if (variant_has_hops(variant) && grounded_answer && r.reference) {
    std::vector<std::pair<const char*, const QaObject*>> objs{{"reference", &*r.reference}};
    if (r.intermediate) objs.push_back({"intermediate", &*r.intermediate});
    for (const auto& [role, obj] : objs) {
      HopTarget h;
      h.role = role;
      h.pos = static_cast<int>(ex.input.size() + a.size());
      h.where = loc_target(*obj, scene);
      ex.hops.push_back(h);
      a.push_back(tok.loc_id());
    }
  }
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
    const LocTarget t = loc_target(*r.target, scene);
    ex.has_box = t.has_box;
    ex.box = t.box;
  }
  return ex;
}

LocTarget answer_target(const QuestionExample& ex) { return {ex.gt_xy, ex.has_box, ex.box}; }

bool is_positive(const LocTarget& t, float px, float py, float margin, float radius) {
  if (!t.has_box) {
    float dx = px - t.xy[0], dy = py - t.xy[1];
    return dx * dx + dy * dy <= radius * radius;
  }
  return t.box.contains_xy(px, py, margin);
}

bool is_positive(const QuestionExample& ex, float px, float py, float margin, float radius) {
  return is_positive(answer_target(ex), px, py, margin, radius);
}

}  // namespace model
