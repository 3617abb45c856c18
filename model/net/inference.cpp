// InferenceSession: one loaded checkpoint, one cached scan, greedy answers with traces.
#include "model/net/inference.h"

#include <chrono>
#include <cstdlib>
#include <optional>
#include <stdexcept>

#include "model/net/checkpoint.h"
#include "model/net/examples.h"
#include "model/net/spatial_lm.h"

namespace model {

using namespace model::net;

namespace {
double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}
constexpr int kMaxAnswerTokens = 4;
constexpr int kMaxHops = 2;   // reference, intermediate
constexpr int kHopTopK = 5;   // proposals kept per hop in the trace
}  // namespace

std::string default_checkpoint_path() {
  if (const char* p = std::getenv("SL_CHECKPOINT"); p && *p) return p;
  std::string root = SL_SOURCE_DIR;
  if (const char* r = std::getenv("SL_SOURCE_DIR"); r && *r) root = r;
  return root + "/assets/model/spatiallidar_lm.ckpt";
}

struct InferenceSession::Impl {
  std::string path;
  NetConfig cfg;
  Tokenizer tok;
  SpatialLm model{nullptr};
  bool has_scene = false;
  std::string sample_token;
  size_t num_points = 0;
  ScanState st;
  double encoder_ms = 0;
};

InferenceSession::InferenceSession(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
InferenceSession::InferenceSession(InferenceSession&&) noexcept = default;
InferenceSession& InferenceSession::operator=(InferenceSession&&) noexcept = default;
InferenceSession::~InferenceSession() = default;

InferenceSession InferenceSession::load(const std::string& path) {
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  Checkpoint ck = read_checkpoint(path);
  if (ck.kind != "model")
    throw std::runtime_error(path + ": this is a '" + ck.kind + "' checkpoint; answering needs a trained model (spatiallidar train)");
  check_vocabulary(ck, impl->tok, path);
  impl->cfg = ck.config;
  impl->model = SpatialLm(impl->cfg, impl->tok);
  load_tensors(*impl->model, ck, path);
  impl->model->eval();
  return InferenceSession(std::move(impl));
}

void InferenceSession::encode(const Scene& scene) {
  auto& m = *impl_;
  if (m.has_scene && m.sample_token == scene.sample_token && m.num_points == scene.points.size()) return;
  if (scene.points.empty())
    throw std::runtime_error("scene " + scene.sample_token + " has no points loaded (call model::load_points first)");
  torch::NoGradGuard ng;
  const auto t = std::chrono::steady_clock::now();
  auto in = scan_to_input(scene.points, m.cfg);
  auto out = m.model->encoder->forward(in);
  m.st = m.model->prepare(m.model->encoder->select_tokens(out, in));
  m.encoder_ms = ms_since(t);
  m.has_scene = true;
  m.sample_token = scene.sample_token;
  m.num_points = scene.points.size();
}

namespace {

// Applies one change of the PRL configuration to the three copies the session holds (its own,
// the model's and the PRL head's); the encoded scan's proposals were made with the old values.
template <class Change>
void change_prl_config(InferenceSession::Impl& m, Change change) {
  change(m.cfg);
  change(m.model->cfg);
  if (m.model->prl) change(m.model->prl->cfg);
  m.has_scene = false;
}

}  // namespace

void InferenceSession::set_seed_min_fg(float p) {
  if (!(p >= 0.0f && p < 1.0f))
    throw std::invalid_argument("seed_min_fg: expected a foreground probability in [0, 1), got " + std::to_string(p));
  change_prl_config(*impl_, [p](NetConfig& c) { c.seed_min_fg = p; });
}

void InferenceSession::set_seed_objectness(bool on) {
  change_prl_config(*impl_, [on](NetConfig& c) { c.seed_objectness = on; });
}

bool InferenceSession::has_scene() const { return impl_->has_scene; }
const std::string& InferenceSession::encoded_sample_token() const { return impl_->sample_token; }

Trace InferenceSession::answer(const std::string& question, const std::string& qa_id) {
  auto& m = *impl_;
  if (!m.has_scene) throw std::logic_error("InferenceSession::answer: no scan encoded (call encode first)");
  std::vector<int> ids = prompt_ids(question, m.tok);  // throws UnknownWordsError
  torch::NoGradGuard ng;
  Trace tr;
  tr.qa_id = qa_id;
  tr.model = model_name();
  tr.variant = variant_name(m.cfg.variant);
  tr.encoder_ms = m.encoder_ms;
  tr.sample_token = m.sample_token;
  if (variant_uses_prl(m.cfg.variant))
    tr.prl = PrlParams{m.cfg.r_agg, m.cfg.r_nms, m.cfg.M, m.cfg.seed_min_fg, m.cfg.seed_objectness};
  const auto t_lm = std::chrono::steady_clock::now();
  // Greedy decoding. Every <loc> is read out by PRL from its hidden state; the hop variants
  // feed each readout's proposal back into the next input and ground the reference (and the
  // intermediate) this way before the answer. The last <loc> is the answer's, those before
  // it are hops.
  const bool hops = variant_has_hops(m.cfg.variant);
  const int max_new = kMaxAnswerTokens + (hops ? kMaxHops : 0);
  std::vector<int> gen;
  std::vector<int> loc_pos;          // index in ids of each generated <loc>
  std::vector<torch::Tensor> h_locs;  // its hidden state (1,d), once the LM has run over it
  std::vector<std::pair<int, torch::Tensor>> feedback;  // (position, (d)) hop feedback inputs
  std::optional<PrlOutput> last_readout;  // PRL of the newest <loc>, where the loop already ran it
  for (int k = 0; k <= max_new; ++k) {
    auto x = torch::tensor(std::vector<int64_t>(ids.begin(), ids.end()), torch::kLong).unsqueeze(0);  // (1,T)
    torch::Tensor extra;
    if (!feedback.empty()) {
      extra = torch::zeros({1, x.size(1), m.cfg.d_model});
      for (const auto& [at, v] : feedback) extra[0][at] = v;
    }
    auto hidden = m.model->run_questions(m.st, x, extra);  // (1,T,d)
    if (h_locs.size() < loc_pos.size()) {
      h_locs.push_back(hidden[0][loc_pos.back()].unsqueeze(0));  // (1,d)
      if (hops && static_cast<int>(h_locs.size()) <= kMaxHops) {
        auto out = m.model->prl->forward(h_locs.back(), m.st.props, m.st.tokens.F, m.st.tokens.c);
        last_readout = out;
        static const char* kRoles[] = {"reference", "intermediate"};
        TraceHop hop;
        hop.role = kRoles[h_locs.size() - 1];
        hop.j_star = static_cast<int>(out.j_star[0].item<int64_t>());
        hop.p_hat = Vec2f{out.p_hat[0][0].item<float>(), out.p_hat[0][1].item<float>()};
        auto top = out.alpha[0].topk(std::min<int64_t>(kHopTopK, out.alpha.size(1)));
        for (int64_t n = 0; n < std::get<0>(top).size(0); ++n) {
          hop.top_alpha.push_back(std::get<0>(top)[n].item<float>());
          hop.top_index.push_back(static_cast<int>(std::get<1>(top)[n].item<int64_t>()));
        }
        tr.hops.push_back(hop);
        feedback.emplace_back(static_cast<int>(ids.size()), m.model->hop_feedback(m.st, out.j_star)[0]);
      }
    }
    if (k == max_new || static_cast<int>(ids.size()) >= m.cfg.max_text_len) break;
    int next = static_cast<int>(m.model->lm->logits(hidden[0][-1]).argmax().item<int64_t>());
    if (next == m.tok.eos_id()) break;
    ids.push_back(next);
    gen.push_back(next);
    if (next == m.tok.loc_id()) loc_pos.push_back(static_cast<int>(ids.size()) - 1);
  }
  torch::Tensor h_loc = h_locs.empty() ? torch::Tensor() : h_locs.back();
  // The hops are internal: the answer is what follows them, as docs/qa_rules.md writes it.
  if (tr.hops.size() == h_locs.size() && !tr.hops.empty()) tr.hops.pop_back();  // the last <loc> is the answer
  size_t hop_locs = tr.hops.size();
  for (auto it = gen.begin(); it != gen.end() && hop_locs > 0;)
    if (*it == m.tok.loc_id()) {
      it = gen.erase(it);
      --hop_locs;
    } else {
      ++it;
    }
  tr.lm_ms = ms_since(t_lm);
  tr.answer_text = m.tok.decode(gen);
  std::vector<int> bins;
  for (int id : gen) {
    if (m.tok.is_class(id) && !tr.pred_class) tr.pred_class = m.tok.word(id);
    if (m.tok.is_bin(id)) bins.push_back(id);
  }
  if (m.cfg.variant == Variant::language_ce && bins.size() >= 2)
    tr.pred_xy = Vec2f{static_cast<float>(m.tok.bin_value(bins[0])), static_cast<float>(m.tok.bin_value(bins[1]))};

  const auto& c = m.st.tokens.c;  // (P,2)
  auto ca = c.accessor<float, 2>();
  for (int64_t i = 0; i < c.size(0); ++i) tr.token_c.push_back({ca[i][0], ca[i][1]});
  if (variant_uses_prl(m.cfg.variant)) {
    auto a = m.st.props.a.contiguous();
    tr.token_a.assign(a.data_ptr<float>(), a.data_ptr<float>() + a.numel());
  }
  if (h_loc.defined()) {
    const auto t_prl = std::chrono::steady_clock::now();
    if (m.cfg.variant == Variant::smooth_l1) {
      auto p = m.model->regress(h_loc)[0];
      tr.pred_xy = Vec2f{p[0].item<float>(), p[1].item<float>()};
    } else if (variant_uses_prl(m.cfg.variant)) {
      const auto& pr = m.st.props;
      // The answer's readout: the loop ran it already where it was within the first kMaxHops.
      const bool ran = last_readout && h_locs.size() <= static_cast<size_t>(kMaxHops);
      auto out = ran ? *last_readout : m.model->prl->forward(h_loc, pr, m.st.tokens.F, c);
      auto o = pr.o.accessor<float, 2>();
      auto p = pr.p.accessor<float, 2>();
      auto s = out.s[0].contiguous();
      auto al = out.alpha[0].contiguous();
      auto members = pr.member.sum(1).contiguous();
      auto sa = s.accessor<float, 1>();
      auto aa = al.accessor<float, 1>();
      auto ma = members.accessor<int64_t, 1>();
      for (int64_t j = 0; j < pr.o.size(0); ++j)
        tr.proposals.push_back({{o[j][0], o[j][1]}, {p[j][0], p[j][1]}, sa[j], aa[j], static_cast<int>(ma[j])});
      tr.j_star = static_cast<int>(out.j_star[0].item<int64_t>());
      tr.p_coarse = Vec2f{out.p_coarse[0][0].item<float>(), out.p_coarse[0][1].item<float>()};
      auto ref = out.ref[0].contiguous();
      auto beta = out.beta[0].contiguous();
      auto ra = ref.accessor<bool, 1>();
      auto ba = beta.accessor<float, 1>();
      for (int64_t i = 0; i < ref.size(0); ++i)
        if (ra[i]) {
          tr.beta_index.push_back(static_cast<int>(i));
          tr.beta.push_back(ba[i]);
        }
      tr.fallback = out.fallback[0].item<bool>();
      tr.pred_xy = Vec2f{out.p_hat[0][0].item<float>(), out.p_hat[0][1].item<float>()};
      if (out.offset.defined()) tr.offset = Vec2f{out.offset[0][0].item<float>(), out.offset[0][1].item<float>()};
    }
    tr.prl_ms = ms_since(t_prl);
  }
  return tr;
}

const NetConfig& InferenceSession::config() const { return impl_->cfg; }
const Tokenizer& InferenceSession::tokenizer() const { return impl_->tok; }
Variant InferenceSession::variant() const { return impl_->cfg.variant; }
const std::string& InferenceSession::checkpoint_path() const { return impl_->path; }

std::string InferenceSession::model_name() const {
  auto slash = impl_->path.find_last_of('/');
  return slash == std::string::npos ? impl_->path : impl_->path.substr(slash + 1);
}

}  // namespace model
