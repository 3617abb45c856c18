// `spatiallidar ask`: one typed question about one keyframe, with the trace summary.
#include <cstdio>
#include <vector>

#include "app/cli/args.h"
#include "app/cli/commands.h"
#include "app/cli/dataset_args.h"
#include "model/dataset.h"
#include "model/net/inference.h"

namespace app {

namespace {

std::vector<OptionDef> ask_options() {
  return joined(dataset_option_defs(), {opt::checkpoint, opt::sample.with_help("the keyframe to ask about")});
}

}  // namespace

int cmd_ask(int argc, char** argv) {
  Args a(argc, argv,
         "usage: spatiallidar ask --dataroot D --sample TOKEN [options] \"question\"\n"
         "Answers one question (e.g. \"What is in front of the car at (3.25, -10.50)?\") with the\n"
         "shipped model by default; words outside the vocabulary are named, not guessed.\n",
         ask_options(), "QUESTION");
  if (a.answered_help()) return 0;
  if (a.positional().size() != 1) throw UsageError("expected exactly one question (quote it)");
  const std::string question = a.positional()[0];
  auto session = model::InferenceSession::load(a.get("checkpoint", model::default_checkpoint_path()));
  // Check the words before loading any data, so a typo fails fast.
  auto tk = session.tokenizer().tokenize(question);
  if (!tk.unknown.empty()) throw model::UnknownWordsError(tk.unknown);
  if (tk.ids.empty()) throw UsageError("the question is empty (no words, only spaces or punctuation)");
  const model::LoadOptions lo = dataset_options(a);
  auto ds = model::load_dataset(lo);
  const std::string token = a.required("sample");
  model::Scene* scene = nullptr;
  for (auto& s : ds.keyframes)
    if (s.sample_token == token) scene = &s;
  if (!scene) throw std::runtime_error(lo.dataroot + ": no keyframe with sample token '" + token + "'");
  model::load_points(*scene);
  session.encode(*scene);
  auto tr = session.answer(question, token + "/ask");
  std::printf("answer: %s\n", tr.answer_text.c_str());
  if (tr.pred_class) std::printf("class: %s\n", tr.pred_class->c_str());
  if (tr.pred_xy) std::printf("p^ (BEV, m): (%.2f, %.2f)\n", (*tr.pred_xy)[0], (*tr.pred_xy)[1]);
  if (tr.j_star >= 0) {
    const auto& pj = tr.proposals[static_cast<size_t>(tr.j_star)];
    std::printf("PRL: %zu proposals, j* = %d (alpha %.3f, centre (%.2f, %.2f), %d members), p~ = (%.2f, %.2f), "
                "|N_ref| = %zu%s\n",
                tr.proposals.size(), tr.j_star, pj.alpha, pj.p[0], pj.p[1], pj.members, (*tr.p_coarse)[0],
                (*tr.p_coarse)[1], tr.beta_index.size(), tr.fallback ? " (fallback to p~)" : "");
  }
  std::printf("point tokens: %zu; timing: encoder %.1f ms, LM %.1f ms, PRL %.1f ms (%s, %s)\n", tr.token_c.size(),
              tr.encoder_ms, tr.lm_ms, tr.prl_ms, tr.model.c_str(), tr.variant.c_str());
  return 0;
}

}  // namespace app
