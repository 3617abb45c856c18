// Trace writer, format 2 (docs/traces.md): self-contained records or scan blocks plus question
// records. JSON is written by hand so that every float prints as the shortest decimal that
// reads back to the same float32, which keeps a val-sized traces file small and exact.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>

#include "model/json_util.h"
#include "model/output_file.h"
#include "model/trace.h"

namespace model {

bool operator==(const TraceHop& a, const TraceHop& b) {
  return a.role == b.role && a.top_index == b.top_index && a.top_alpha == b.top_alpha && a.j_star == b.j_star &&
         a.p_hat == b.p_hat;
}

static bool same_prl(const std::optional<PrlParams>& a, const std::optional<PrlParams>& b) {
  if (a.has_value() != b.has_value()) return false;
  return !a || (a->r_agg == b->r_agg && a->r_nms == b->r_nms && a->M == b->M && a->seed_min_fg == b->seed_min_fg &&
                 a->seed_objectness == b->seed_objectness);
}

static bool same_proposal(const TraceProposal& a, const TraceProposal& b) {
  return a.o == b.o && a.p == b.p && a.s == b.s && a.alpha == b.alpha && a.members == b.members;
}

bool operator==(const Trace& a, const Trace& b) {
  if (a.proposals.size() != b.proposals.size()) return false;
  for (size_t j = 0; j < a.proposals.size(); ++j)
    if (!same_proposal(a.proposals[j], b.proposals[j])) return false;
  return a.qa_id == b.qa_id && a.model == b.model && a.variant == b.variant && a.answer_text == b.answer_text &&
         a.pred_class == b.pred_class && a.pred_xy == b.pred_xy && a.token_c == b.token_c && a.token_a == b.token_a &&
         a.j_star == b.j_star && a.p_coarse == b.p_coarse && a.beta_index == b.beta_index && a.beta == b.beta &&
         a.fallback == b.fallback && a.encoder_ms == b.encoder_ms && a.lm_ms == b.lm_ms && a.prl_ms == b.prl_ms &&
         a.sample_token == b.sample_token && same_prl(a.prl, b.prl) && a.hops == b.hops && a.offset == b.offset;
}

namespace {

// Appends JSON values to one string. Non-finite numbers become null, which every reader
// reports as "expected a finite number": a model that produced NaN is told so by check-traces.
struct Out {
  std::string& s;

  void raw(const char* t) { s += t; }
  void key(const char* k) {
    if (!s.empty() && s.back() != '{' && s.back() != '[') s += ',';
    s += '"';
    s += k;
    s += "\":";
  }
  void sep() {
    if (s.back() != '[' && s.back() != '{') s += ',';
  }
  void num(float v) {
    if (!std::isfinite(v)) { s += "null"; return; }
    char b[32];
    auto r = std::to_chars(b, b + sizeof b, v);  // shortest round trip
    s.append(b, r.ptr);
  }
  void num(double v) {
    if (!std::isfinite(v)) { s += "null"; return; }
    char b[32];
    auto r = std::to_chars(b, b + sizeof b, v);
    s.append(b, r.ptr);
  }
  void num(int v) { s += std::to_string(v); }
  void str(const std::string& v) {
    s += '"';
    for (unsigned char ch : v) {
      if (ch == '"') s += "\\\"";
      else if (ch == '\\') s += "\\\\";
      else if (ch < 0x20) {
        char b[8];
        std::snprintf(b, sizeof b, "\\u%04x", ch);
        s += b;
      } else {
        s += static_cast<char>(ch);
      }
    }
    s += '"';
  }
  void xy(const Vec2f& v) {
    s += '[';
    num(v[0]);
    s += ',';
    num(v[1]);
    s += ']';
  }
  void opt_xy(const std::optional<Vec2f>& v) {
    if (v) xy(*v);
    else s += "null";
  }
  template <class T>
  void list(const std::vector<T>& v) {
    s += '[';
    for (size_t i = 0; i < v.size(); ++i) {
      if (i) s += ',';
      num(v[i]);
    }
    s += ']';
  }
  void xy_list(const std::vector<Vec2f>& v) {
    s += '[';
    for (size_t i = 0; i < v.size(); ++i) {
      if (i) s += ',';
      xy(v[i]);
    }
    s += ']';
  }
};

void write_prl(Out& o, const PrlParams& p) {
  o.key("prl");
  o.raw("{");
  o.key("r_agg");
  o.num(p.r_agg);
  o.key("r_nms");
  o.num(p.r_nms);
  o.key("M");
  o.num(p.M);
  if (p.seed_min_fg > 0) {  // absent: the paper's seeds
    o.key("seed_min_fg");
    o.num(p.seed_min_fg);
  }
  if (p.seed_objectness) {  // absent: no objectness gate
    o.key("seed_objectness");
    o.raw("true");
  }
  o.raw("}");
}

void write_tokens(Out& o, const Trace& t) {
  o.key("tokens");
  o.raw("{");
  o.key("c");
  o.xy_list(t.token_c);
  o.key("a");
  o.list(t.token_a);
  o.raw("}");
}

// The head shared by both record forms: which query, which model, what it answered.
void write_head(Out& o, const Trace& t) {
  o.key("format");
  o.num(kTraceFormat);
  o.key("qa_id");
  o.str(t.qa_id);
}

void write_answer(Out& o, const Trace& t) {
  o.key("model");
  o.str(t.model);
  o.key("variant");
  o.str(t.variant);
  o.key("answer_text");
  o.str(t.answer_text);
  o.key("pred_class");
  if (t.pred_class) o.str(*t.pred_class);
  else o.raw("null");
  o.key("pred_xy");
  o.opt_xy(t.pred_xy);
}

// What follows the proposals in both forms: j*, p~, beta over N_ref, hops, timing.
void write_tail(Out& o, const Trace& t) {
  o.key("j_star");
  o.num(t.j_star);
  o.key("p_coarse");
  o.opt_xy(t.p_coarse);
  o.key("beta");
  o.raw("{");
  o.key("index");
  o.list(t.beta_index);
  o.key("beta");
  o.list(t.beta);
  o.raw("}");
  o.key("fallback");
  o.raw(t.fallback ? "true" : "false");
  if (t.offset) {
    o.key("offset");
    o.opt_xy(t.offset);
  }
  if (!t.hops.empty()) {
    o.key("hops");
    o.raw("[");
    for (const auto& h : t.hops) {
      o.sep();
      o.raw("{");
      o.key("role");
      o.str(h.role);
      o.key("top");
      o.raw("{");
      o.key("index");
      o.list(h.top_index);
      o.key("alpha");
      o.list(h.top_alpha);
      o.raw("}");
      o.key("j_star");
      o.num(h.j_star);
      o.key("p_hat");
      o.opt_xy(h.p_hat);
      o.raw("}");
    }
    o.raw("]");
  }
  o.key("timing_ms");
  o.raw("{");
  o.key("encoder");
  o.num(t.encoder_ms);
  o.key("lm");
  o.num(t.lm_ms);
  o.key("prl");
  o.num(t.prl_ms);
  o.raw("}");
}

void write_scan_block(Out& o, const std::string& id, const Trace& geometry, const Trace& tokens) {
  o.raw("{");
  o.key("format");
  o.num(kTraceFormat);
  o.key("kind");
  o.str("scan");
  o.key("id");
  o.str(id);
  o.key("sample_token");
  o.str(tokens.sample_token);
  if (tokens.prl) write_prl(o, *tokens.prl);
  write_tokens(o, tokens);
  o.key("proposals");
  o.raw("{");
  std::vector<Vec2f> seeds, centres;
  std::vector<int> members;
  for (const auto& p : geometry.proposals) {
    seeds.push_back(p.o);
    centres.push_back(p.p);
    members.push_back(p.members);
  }
  o.key("o");
  o.xy_list(seeds);
  o.key("p");
  o.xy_list(centres);
  o.key("members");
  o.list(members);
  o.raw("}}\n");
}

void write_question(Out& o, const std::string& block_id, const Trace& t) {
  o.raw("{");
  write_head(o, t);
  o.key("scan");
  o.str(block_id);
  write_answer(o, t);
  if (!t.proposals.empty()) {
    std::vector<float> s, alpha;
    for (const auto& p : t.proposals) {
      s.push_back(p.s);
      alpha.push_back(p.alpha);
    }
    o.key("scores");
    o.raw("{");
    o.key("s");
    o.list(s);
    o.key("alpha");
    o.list(alpha);
    o.raw("}");
  }
  write_tail(o, t);
  o.raw("}\n");
}

bool same_geometry(const std::vector<TraceProposal>& a, const std::vector<TraceProposal>& b) {
  if (a.size() != b.size()) return false;
  for (size_t j = 0; j < a.size(); ++j)
    if (a[j].o != b[j].o || a[j].p != b[j].p || a[j].members != b[j].members) return false;
  return true;
}

// Whether `t` can share the scan block of `first` (and of the pending traces' geometry `g`).
bool same_scan(const Trace& first, const Trace* g, const Trace& t) {
  if (t.sample_token.empty() || t.sample_token != first.sample_token) return false;
  if (t.token_c != first.token_c || t.token_a != first.token_a || !same_prl(t.prl, first.prl)) return false;
  return t.proposals.empty() || !g || same_geometry(g->proposals, t.proposals);
}

}  // namespace

std::string trace_to_json_line(const Trace& t) {
  std::string s;
  Out o{s};
  o.raw("{");
  write_head(o, t);
  if (!t.sample_token.empty()) {
    o.key("sample_token");
    o.str(t.sample_token);
  }
  write_answer(o, t);
  if (t.prl) write_prl(o, *t.prl);
  write_tokens(o, t);
  o.key("proposals");
  o.raw("[");
  for (const auto& p : t.proposals) {
    o.sep();
    o.raw("{");
    o.key("o");
    o.xy(p.o);
    o.key("p");
    o.xy(p.p);
    o.key("s");
    o.num(p.s);
    o.key("alpha");
    o.num(p.alpha);
    o.key("members");
    o.num(p.members);
    o.raw("}");
  }
  o.raw("]");
  write_tail(o, t);
  o.raw("}");
  return s;
}

TraceWriter::TraceWriter(const std::string& path, const std::vector<std::string>& inputs, TraceLayout layout)
    : layout_(layout) {
  file_.emplace(path, inputs);
}

// In the streamed form the text buffer holds at most one scan's lines before it goes to disk.
void TraceWriter::drain() {
  if (!file_ || text_.empty()) return;
  file_->write(text_);
  text_.clear();
}

void TraceWriter::add(const Trace& t) {
  if (layout_ == TraceLayout::per_question || t.sample_token.empty()) {
    flush_scan();
    text_ += trace_to_json_line(t);
    text_ += '\n';
    drain();
    return;
  }
  if (!pending_.empty()) {
    const Trace* g = nullptr;
    for (const auto& p : pending_)
      if (!p.proposals.empty()) { g = &p; break; }
    if (!same_scan(pending_.front(), g, t)) flush_scan();
  }
  pending_.push_back(t);
}

void TraceWriter::flush_scan() {
  if (pending_.empty()) return;
  const Trace& first = pending_.front();
  const Trace* g = &first;
  for (const auto& p : pending_)
    if (!p.proposals.empty()) { g = &p; break; }
  // Block ids are the sample token, suffixed where the same scan comes again with other data
  // (another model's tokens in a concatenated file).
  std::string id = first.sample_token;
  int n = 1;
  while (used_ids_.count(id)) id = first.sample_token + "#" + std::to_string(++n);
  used_ids_.insert(id);
  Out o{text_};
  write_scan_block(o, id, *g, first);
  for (const auto& t : pending_) write_question(o, id, t);
  pending_.clear();
  drain();
}

const std::string& TraceWriter::text() {
  flush_scan();
  return text_;
}

void TraceWriter::commit() {
  flush_scan();
  drain();
  if (file_) file_->commit();
}

std::string traces_to_jsonl(const std::vector<Trace>& traces, TraceLayout layout) {
  TraceWriter w(layout);
  for (const auto& t : traces) w.add(t);
  return w.text();
}

void write_traces_jsonl(const std::string& path, const std::vector<Trace>& traces, TraceLayout layout) {
  write_output(path, traces_to_jsonl(traces, layout));
}

}  // namespace model
