// Trace reader for formats 1 and 2 (docs/traces.md). It checks every value (type, finite,
// in range) and every index and length against the record and its scan block, and collects
// each problem as "path:line: field: expected" instead of stopping at the first one, so
// `check-traces` can list them all and the other readers can quote the first.
#include <cfloat>
#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <optional>
#include <map>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "model/input_file.h"
#include "model/json_util.h"
#include "model/trace.h"

namespace model {

namespace {

using json = nlohmann::json;

constexpr double kMaxCoordinate = 1e4;  // m; a BEV coordinate farther than 10 km is not a LiDAR point
constexpr double kMaxScore = FLT_MAX;   // s_j and a_i are any finite float32
constexpr long kMaxCount = 1 << 24;

std::string num_text(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

// Python's json writes NaN and Infinity, which are not JSON. They are read as marked strings so
// that the field holding one is named ("got NaN") instead of the whole line failing to parse.
constexpr char kNonFiniteMark = '\x01';

std::optional<std::string> mark_non_finite(const std::string& line) {
  std::string out;
  bool in_string = false, changed = false;
  for (size_t i = 0; i < line.size(); ++i) {
    const char ch = line[i];
    if (in_string) {
      out += ch;
      if (ch == '\\' && i + 1 < line.size()) out += line[++i];
      else if (ch == '"') in_string = false;
      continue;
    }
    if (ch == '"') in_string = true;
    bool hit = false;
    for (const char* word : {"-Infinity", "Infinity", "NaN"}) {
      const size_t n = std::strlen(word);
      if (line.compare(i, n, word) == 0) {
        out += std::string("\"\\u0001") + word + "\"";  // kNonFiniteMark, escaped as JSON wants
        i += n - 1;
        hit = changed = true;
        break;
      }
    }
    if (!hit) out += ch;
  }
  if (!changed) return std::nullopt;
  return out;
}

std::string got(const json& v) {
  if (v.is_number()) return "got " + num_text(v.get<double>());
  if (v.is_string() && !v.get_ref<const std::string&>().empty() && v.get_ref<const std::string&>()[0] == kNonFiniteMark)
    return "got " + v.get<std::string>().substr(1);
  if (v.is_string()) return "got a string";
  return std::string("got ") + v.type_name();
}

std::string sub(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string at(const std::string& path, size_t i) { return path + "[" + std::to_string(i) + "]"; }

class Checker {
 public:
  Checker(std::string where, std::vector<TraceProblem>& out) : where_(std::move(where)), out_(out), start_(out.size()) {}

  void bad(const std::string& field, const std::string& expected) { out_.push_back({where_, field, expected}); }
  bool ok() const { return out_.size() == start_; }

  // The member `key` of `obj`; null (and a problem when required) where it is absent.
  const json* find(const json& obj, const std::string& path, const char* key, bool required) {
    auto it = obj.find(key);
    if (it != obj.end()) return &*it;
    if (required) bad(sub(path, key), "present (a required field)");
    return nullptr;
  }
  const json* object(const json& obj, const std::string& path, const char* key, bool required) {
    const json* v = find(obj, path, key, required);
    if (v && !v->is_object()) {
      bad(sub(path, key), "an object, " + got(*v));
      return nullptr;
    }
    return v;
  }
  const json* array(const json& obj, const std::string& path, const char* key, bool required) {
    const json* v = find(obj, path, key, required);
    if (v && !v->is_array()) {
      bad(sub(path, key), "an array, " + got(*v));
      return nullptr;
    }
    return v;
  }

  bool real(const json& v, const std::string& field, double lo, double hi, double& out) {
    if (!v.is_number()) {
      bad(field, "a finite number, " + got(v));
      return false;
    }
    const double d = v.get<double>();
    if (!std::isfinite(d) || d < lo || d > hi) {
      bad(field, "a number in [" + num_text(lo) + ", " + num_text(hi) + "], " + got(v));
      return false;
    }
    out = d;
    return true;
  }
  bool real(const json& v, const std::string& field, double lo, double hi, float& out) {
    double d = 0;
    if (!real(v, field, lo, hi, d)) return false;
    out = static_cast<float>(d);
    return true;
  }
  bool integer(const json& v, const std::string& field, long lo, long hi, int& out) {
    if (!v.is_number_integer()) {
      bad(field, "an integer, " + got(v));
      return false;
    }
    const long long i = v.is_number_unsigned() ? static_cast<long long>(std::min<unsigned long long>(v.get<unsigned long long>(), 1ull << 62))
                                               : v.get<long long>();
    if (i < lo || i > hi) {
      bad(field, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], " + got(v));
      return false;
    }
    out = static_cast<int>(i);
    return true;
  }
  // [x, y] in metres (a third value, z, is accepted for token centres and not kept).
  bool xy(const json& v, const std::string& field, Vec2f& out, bool allow_z = false) {
    if (!v.is_array() || v.size() < 2 || v.size() > (allow_z ? 3u : 2u)) {
      bad(field, std::string(allow_z ? "[x, y] or [x, y, z]" : "[x, y]") + " in metres, " +
                     (v.is_array() ? "got " + std::to_string(v.size()) + " values" : got(v)));
      return false;
    }
    bool good = true;
    for (size_t k = 0; k < v.size(); ++k) {
      float c = 0;
      good &= real(v[k], at(field, k), -kMaxCoordinate, kMaxCoordinate, c);
      if (k < 2) out[k] = c;
    }
    return good;
  }
  void opt_xy(const json& obj, const char* key, std::optional<Vec2f>& out) {
    const json* v = find(obj, "", key, false);
    if (!v || v->is_null()) return;
    Vec2f p{};
    if (xy(*v, key, p)) out = p;
  }
  bool string(const json& obj, const std::string& path, const char* key, bool required, std::string& out) {
    const json* v = find(obj, path, key, required);
    if (!v) return false;
    if (!v->is_string()) {
      bad(sub(path, key), "a string, " + got(*v));
      return false;
    }
    out = v->get<std::string>();
    return true;
  }

  // Arrays report their first kMaxPerArray bad entries one by one, then how many more there are.
  template <class T>
  void numbers(const json& arr, const std::string& field, double lo, double hi, std::vector<T>& out) {
    out.reserve(arr.size());
    each(arr, field, [&](Checker& c, const json& e, const std::string& f) {
      T v = std::is_same_v<T, int> ? T(-1) : T(0);  // -1: not a valid index
      if constexpr (std::is_same_v<T, int>) c.integer(e, f, static_cast<long>(lo), static_cast<long>(hi), v);
      else c.real(e, f, lo, hi, v);
      out.push_back(v);
    });
  }
  void points(const json& arr, const std::string& field, std::vector<Vec2f>& out, bool allow_z) {
    out.reserve(arr.size());
    each(arr, field, [&](Checker& c, const json& e, const std::string& f) {
      Vec2f p{};
      c.xy(e, f, p, allow_z);
      out.push_back(p);
    });
  }
  template <class F>
  void each(const json& arr, const std::string& field, F&& check_one) {
    constexpr size_t kMaxPerArray = 3;
    const size_t before = out_.size();
    std::vector<TraceProblem> quiet;
    Checker silent(where_, quiet);
    size_t more = 0;
    for (size_t i = 0; i < arr.size(); ++i) {
      if (out_.size() - before < kMaxPerArray) {
        check_one(*this, arr[i], at(field, i));
      } else {
        const size_t q = quiet.size();
        check_one(silent, arr[i], at(field, i));
        more += quiet.size() > q;
      }
    }
    if (more) bad(field, std::to_string(more) + " more entries with problems like the ones above");
  }
  void same_length(const std::string& field, size_t n, const std::string& other, size_t m) {
    if (n != m)
      bad(field, "as many entries as " + other + " (" + std::to_string(m) + "), got " + std::to_string(n));
  }

 private:
  std::string where_;
  std::vector<TraceProblem>& out_;
  size_t start_;
};

// The query-independent part of a scan: tokens (c, a), proposal geometry (o, p, members), PRL.
struct ScanBlock {
  Trace data;
  int line = 0;
  bool valid = true;
  TraceLineRef where;  // its line in the file (for for_each_trace_in_file)
};

void read_prl(const json& j, Checker& ck, std::optional<PrlParams>& out) {
  const json* p = ck.object(j, "", "prl", false);
  if (!p) return;
  PrlParams prl;
  if (const json* v = ck.find(*p, "prl", "r_agg", true)) ck.real(*v, "prl.r_agg", 1e-6, 1e3, prl.r_agg);
  if (const json* v = ck.find(*p, "prl", "r_nms", true)) ck.real(*v, "prl.r_nms", 0, 1e3, prl.r_nms);
  if (const json* v = ck.find(*p, "prl", "M", true)) ck.integer(*v, "prl.M", 0, kMaxCount, prl.M);
  if (const json* v = ck.find(*p, "prl", "seed_min_fg", false))
    ck.real(*v, "prl.seed_min_fg", 0, 0.9999, prl.seed_min_fg);
  if (const json* v = ck.find(*p, "prl", "seed_objectness", false)) {
    if (v->is_boolean()) prl.seed_objectness = v->get<bool>();
    else ck.bad("prl.seed_objectness", "true or false, " + got(*v));
  }
  out = prl;
}

void read_tokens(const json& j, Checker& ck, Trace& t) {
  const json* tok = ck.object(j, "", "tokens", true);
  if (!tok) return;
  if (const json* c = ck.array(*tok, "tokens", "c", true)) ck.points(*c, "tokens.c", t.token_c, true);
  // `a` may be empty: a model without a proposal score (language_ce) has none.
  if (const json* a = ck.array(*tok, "tokens", "a", true)) {
    ck.numbers(*a, "tokens.a", -kMaxScore, kMaxScore, t.token_a);
    if (!t.token_a.empty()) ck.same_length("tokens.a", t.token_a.size(), "tokens.c", t.token_c.size());
  }
}

// Self-contained proposals: [{o, p, s, alpha, members}, ...].
void read_inline_proposals(const json& j, Checker& ck, Trace& t) {
  const json* props = ck.array(j, "", "proposals", true);
  if (!props) return;
  const long p_count = static_cast<long>(t.token_c.size());
  for (size_t k = 0; k < props->size(); ++k) {
    const std::string f = at("proposals", k);
    const json& e = (*props)[k];
    TraceProposal tp;
    if (!e.is_object()) {
      ck.bad(f, "an object {o, p, s, alpha, members}, " + got(e));
    } else {
      if (const json* v = ck.find(e, f, "o", true)) ck.xy(*v, f + ".o", tp.o);
      if (const json* v = ck.find(e, f, "p", true)) ck.xy(*v, f + ".p", tp.p);
      if (const json* v = ck.find(e, f, "s", true)) ck.real(*v, f + ".s", -kMaxScore, kMaxScore, tp.s);
      if (const json* v = ck.find(e, f, "alpha", true)) ck.real(*v, f + ".alpha", 0, 1, tp.alpha);
      if (const json* v = ck.find(e, f, "members", true)) ck.integer(*v, f + ".members", 0, p_count, tp.members);
    }
    t.proposals.push_back(tp);
  }
}

void read_scan_block(const json& j, Checker& ck, ScanBlock& b, int version) {
  if (version < 2) ck.bad("kind", "absent in a format 1 record (scan blocks are format 2)");
  Trace& t = b.data;
  ck.string(j, "", "sample_token", true, t.sample_token);
  read_prl(j, ck, t.prl);
  read_tokens(j, ck, t);
  const json* props = ck.object(j, "", "proposals", true);
  if (!props) return;
  std::vector<Vec2f> o, p;
  std::vector<int> members;
  const json* jo = ck.array(*props, "proposals", "o", true);
  const json* jp = ck.array(*props, "proposals", "p", true);
  const json* jm = ck.array(*props, "proposals", "members", true);
  if (jo) ck.points(*jo, "proposals.o", o, false);
  if (jp) ck.points(*jp, "proposals.p", p, false);
  if (jm) ck.numbers(*jm, "proposals.members", 0, static_cast<double>(t.token_c.size()), members);
  if (!jo || !jp || !jm) return;
  ck.same_length("proposals.p", p.size(), "proposals.o", o.size());
  ck.same_length("proposals.members", members.size(), "proposals.o", o.size());
  if (p.size() != o.size() || members.size() != o.size()) return;
  for (size_t k = 0; k < o.size(); ++k) t.proposals.push_back({o[k], p[k], 0, 0, members[k]});
}

// The per-question scores of a record that refers to a scan block.
void read_scores(const json& j, Checker& ck, const Trace& block, Trace& t) {
  const json* sc = ck.object(j, "", "scores", false);
  if (!sc) return;
  std::vector<float> s, alpha;
  const json* js = ck.array(*sc, "scores", "s", true);
  const json* ja = ck.array(*sc, "scores", "alpha", true);
  if (js) ck.numbers(*js, "scores.s", -kMaxScore, kMaxScore, s);
  if (ja) ck.numbers(*ja, "scores.alpha", 0, 1, alpha);
  if (!js || !ja) return;
  const size_t m = block.proposals.size();
  ck.same_length("scores.s", s.size(), "the scan block's proposals", m);
  ck.same_length("scores.alpha", alpha.size(), "the scan block's proposals", m);
  if (s.size() != m || alpha.size() != m) return;
  t.proposals = block.proposals;
  for (size_t k = 0; k < m; ++k) {
    t.proposals[k].s = s[k];
    t.proposals[k].alpha = alpha[k];
  }
}

void read_beta(const json& j, Checker& ck, Trace& t) {
  const json* beta = ck.object(j, "", "beta", true);
  if (!beta) return;
  const json* ji = ck.array(*beta, "beta", "index", true);
  const json* jb = ck.array(*beta, "beta", "beta", true);
  const double last_token = static_cast<double>(t.token_c.size()) - 1;
  if (ji) ck.numbers(*ji, "beta.index", 0, last_token, t.beta_index);
  if (jb) ck.numbers(*jb, "beta.beta", 0, 1, t.beta);
  if (ji && jb) ck.same_length("beta.beta", t.beta.size(), "beta.index", t.beta_index.size());
  std::set<int> seen;
  for (size_t k = 0; k < t.beta_index.size(); ++k)
    if (t.beta_index[k] >= 0 && !seen.insert(t.beta_index[k]).second) {
      ck.bad(at("beta.index", k), "indices of distinct tokens (N_ref is a set), " + std::to_string(t.beta_index[k]) +
                                      " comes twice");
      break;
    }
}

void read_hops(const json& j, Checker& ck, Trace& t) {
  const json* hops = ck.array(j, "", "hops", false);
  if (!hops) return;
  const double last = static_cast<double>(t.proposals.size()) - 1;
  for (size_t k = 0; k < hops->size(); ++k) {
    const std::string f = at("hops", k);
    const json& e = (*hops)[k];
    TraceHop h;
    if (!e.is_object()) {
      ck.bad(f, "an object {role, top, j_star, p_hat}, " + got(e));
      continue;
    }
    ck.string(e, f, "role", false, h.role);
    if (const json* top = ck.object(e, f, "top", true)) {
      const json* ji = ck.array(*top, f + ".top", "index", true);
      const json* ja = ck.array(*top, f + ".top", "alpha", true);
      if (ji) ck.numbers(*ji, f + ".top.index", 0, last, h.top_index);
      if (ja) ck.numbers(*ja, f + ".top.alpha", 0, 1, h.top_alpha);
      if (ji && ja) ck.same_length(f + ".top.alpha", h.top_alpha.size(), f + ".top.index", h.top_index.size());
    }
    if (const json* v = ck.find(e, f, "j_star", true)) ck.integer(*v, f + ".j_star", -1, static_cast<long>(last), h.j_star);
    if (const json* v = ck.find(e, f, "p_hat", false); v && !v->is_null()) {
      Vec2f p{};
      if (ck.xy(*v, f + ".p_hat", p)) h.p_hat = p;
    }
    t.hops.push_back(std::move(h));
  }
}

void read_timing(const json& j, Checker& ck, Trace& t) {
  const json* tm = ck.object(j, "", "timing_ms", false);
  if (!tm) return;
  const std::pair<const char*, double*> parts[] = {{"encoder", &t.encoder_ms}, {"lm", &t.lm_ms}, {"prl", &t.prl_ms}};
  for (const auto& [key, dst] : parts)
    if (const json* v = ck.find(*tm, "timing_ms", key, false)) ck.real(*v, sub("timing_ms", key), 0, 1e9, *dst);
}

Trace read_question(const json& j, Checker& ck, int version, const std::map<std::string, ScanBlock>& blocks,
                    const ScanBlock** used_block) {
  Trace t;
  ck.string(j, "", "qa_id", true, t.qa_id);
  ck.string(j, "", "model", true, t.model);
  ck.string(j, "", "variant", true, t.variant);
  ck.string(j, "", "answer_text", true, t.answer_text);
  if (const json* v = ck.find(j, "", "pred_class", false); v && !v->is_null()) {
    if (v->is_string()) t.pred_class = v->get<std::string>();
    else ck.bad("pred_class", "a string or null, " + got(*v));
  }
  ck.opt_xy(j, "pred_xy", t.pred_xy);
  std::string scan;
  if (ck.string(j, "", "scan", false, scan)) {
    if (version < 2) ck.bad("scan", "absent in a format 1 record (scan blocks are format 2)");
    // Without its block the record's indices cannot be checked: report the reference alone.
    auto it = blocks.find(scan);
    if (it == blocks.end()) {
      ck.bad("scan", "the id of a scan block on an earlier line, no block '" + scan + "'");
      return t;
    } else if (!it->second.valid) {
      ck.bad("scan", "a valid scan block, block '" + scan + "' (line " + std::to_string(it->second.line) +
                         ") has problems");
      return t;
    } else {
      const Trace& b = it->second.data;
      *used_block = &it->second;
      t.token_c = b.token_c;
      t.token_a = b.token_a;
      t.sample_token = b.sample_token;
      t.prl = b.prl;
      for (const char* key : {"tokens", "proposals", "sample_token", "prl"})
        if (j.contains(key)) ck.bad(key, "absent in a record that refers to a scan block (the block holds it)");
      read_scores(j, ck, b, t);
    }
  } else {
    ck.string(j, "", "sample_token", false, t.sample_token);
    read_prl(j, ck, t.prl);
    read_tokens(j, ck, t);
    read_inline_proposals(j, ck, t);
  }
  if (t.prl && t.prl->M > 0 && static_cast<int>(t.proposals.size()) > t.prl->M)
    ck.bad("proposals", "at most prl.M = " + std::to_string(t.prl->M) + " proposals, got " +
                            std::to_string(t.proposals.size()));
  if (const json* v = ck.find(j, "", "j_star", true)) {
    if (t.proposals.empty() && !(v->is_number_integer() && v->get<long long>() == -1))
      ck.bad("j_star", "-1 in a record without proposals, " + got(*v));
    else if (!t.proposals.empty())
      ck.integer(*v, "j_star", -1, static_cast<long>(t.proposals.size()) - 1, t.j_star);
  }
  ck.opt_xy(j, "p_coarse", t.p_coarse);
  read_beta(j, ck, t);
  if (const json* v = ck.find(j, "", "fallback", true)) {
    if (v->is_boolean()) t.fallback = v->get<bool>();
    else ck.bad("fallback", "true or false, " + got(*v));
  }
  ck.opt_xy(j, "offset", t.offset);
  read_hops(j, ck, t);
  read_timing(j, ck, t);
  return t;
}

struct FileReader {
  std::map<std::string, ScanBlock> blocks;
  TraceReadResult res;
  const ScanBlock* last_block = nullptr;  // the block the last question record referred to

  void line(const std::string& text, const std::string& where, int lineno, const TraceLineRef& ref = {}) {
    last_block = nullptr;
    Checker ck(where, res.problems);
    json j;
    try {
      j = json::parse(text);
    } catch (const json::exception& e) {  // parse errors, and numbers beyond a double (1e999)
      const auto marked = mark_non_finite(text);
      if (!marked || !json::accept(*marked)) {
        ck.bad("record", std::string("valid JSON (") + e.what() + ")");
        return;
      }
      j = json::parse(*marked);
    }
    if (!j.is_object()) {
      ck.bad("record", "a JSON object, " + got(j));
      return;
    }
    int version = 1;
    if (const json* v = ck.find(j, "", "format", false)) {
      if (!v->is_number_integer() || v->get<long long>() < 1) {
        ck.bad("format", "a format version (an integer, 1 or " + std::to_string(kTraceFormat) + "), " + got(*v));
        return;
      }
      if (v->get<long long>() > kTraceFormat) {
        ck.bad("format", "a format this reader knows (1 to " + std::to_string(kTraceFormat) + "); this is format " +
                             std::to_string(v->get<long long>()) +
                             ", written by a newer spatiallidar: update spatiallidar to read it");
        return;
      }
      version = v->get<int>();
    }
    std::string kind;
    if (ck.string(j, "", "kind", false, kind) && kind != "scan") {
      ck.bad("kind", "\"scan\" (a scan block) or absent (a question record), got \"" + kind + "\"");
      return;
    }
    if (kind == "scan") {
      ScanBlock b;
      b.line = lineno;
      b.where = ref;
      std::string id;
      ck.string(j, "", "id", true, id);
      read_scan_block(j, ck, b, version);
      if (auto it = blocks.find(id); it != blocks.end())
        ck.bad("id", "a scan block id not used before, '" + id + "' is also at line " + std::to_string(it->second.line));
      else {
        b.valid = ck.ok();
        blocks.emplace(id, std::move(b));
      }
      return;
    }
    Trace t = read_question(j, ck, version, blocks, &last_block);
    if (!ck.ok()) return;
    res.traces.push_back(std::move(t));
    res.lines.push_back(lineno);
  }
};

[[noreturn]] void throw_first(const TraceReadResult& r) { throw std::runtime_error(r.problems.front().message()); }

}  // namespace

TraceReadResult check_traces_text(const std::string& text, const std::string& path) {
  FileReader fr;
  size_t pos = 0;
  int lineno = 0;
  while (pos <= text.size()) {
    size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) nl = text.size();
    ++lineno;
    const std::string line = text.substr(pos, nl - pos);
    if (line.find_first_not_of(" \t\r") != std::string::npos)
      fr.line(line, path + ":" + std::to_string(lineno), lineno);
    pos = nl + 1;
  }
  return std::move(fr.res);
}

TraceReadResult check_traces_file(const std::string& path) {
  FileReader fr;
  const auto lines = read_lines(path);
  for (size_t i = 0; i < lines.size(); ++i)
    if (lines[i].find_first_not_of(" \t\r") != std::string::npos)
      fr.line(lines[i], path + ":" + std::to_string(i + 1), static_cast<int>(i + 1));
  return std::move(fr.res);
}

std::vector<Trace> read_traces_jsonl(const std::string& path) {
  TraceReadResult r = check_traces_file(path);
  if (!r.problems.empty()) throw_first(r);
  return std::move(r.traces);
}

std::vector<Trace> read_traces_text(const std::string& text, const std::string& path) {
  TraceReadResult r = check_traces_text(text, path);
  if (!r.problems.empty()) throw_first(r);
  return std::move(r.traces);
}

Trace trace_from_json_line(const std::string& line, const std::string& where) {
  FileReader fr;
  fr.line(line, where, 1);
  if (!fr.res.problems.empty()) throw_first(fr.res);
  if (fr.res.traces.empty()) throw std::runtime_error(where + ": record: a question record, got a scan block");
  return std::move(fr.res.traces.front());
}

void for_each_trace_in_file(const std::string& path,
                            const std::function<void(Trace&&, const TraceLineRef&, const TraceLineRef&)>& on_trace) {
  if (const std::string p = input_problem(path); !p.empty()) throw std::runtime_error(p);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  FileReader fr;
  std::string text;
  uint64_t offset = 0;
  int lineno = 0;
  while (std::getline(in, text)) {
    ++lineno;
    const TraceLineRef ref{offset, text.size(), lineno};
    offset += text.size() + 1;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    fr.line(text, path + ":" + std::to_string(lineno), lineno, ref);
    if (!fr.res.problems.empty()) throw_first(fr.res);
    if (fr.res.traces.empty()) continue;  // a scan block
    on_trace(std::move(fr.res.traces.back()), ref, fr.last_block ? fr.last_block->where : TraceLineRef{});
    fr.res.traces.clear();
    fr.res.lines.clear();
  }
  if (in.bad()) throw std::runtime_error(path + ": read error");
}

Trace read_trace_at(const std::string& path, const TraceLineRef& question, const TraceLineRef& block) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  auto read_line = [&](const TraceLineRef& ref) {
    std::string text(ref.length, '\0');
    in.seekg(static_cast<std::streamoff>(ref.offset));
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    if (!in || text.find('\n') != std::string::npos)
      throw std::runtime_error(path + ":" + std::to_string(ref.line) + ": record: the line indexed at byte " +
                               std::to_string(ref.offset) + " (the file changed since it was indexed)");
    return text;
  };
  FileReader fr;
  if (block.length) fr.line(read_line(block), path + ":" + std::to_string(block.line), block.line, block);
  fr.line(read_line(question), path + ":" + std::to_string(question.line), question.line, question);
  if (!fr.res.problems.empty()) throw_first(fr.res);
  if (fr.res.traces.empty())
    throw std::runtime_error(path + ":" + std::to_string(question.line) + ": record: a question record, got a scan block");
  return std::move(fr.res.traces.front());
}

}  // namespace model
