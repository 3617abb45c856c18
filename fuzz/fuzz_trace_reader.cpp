// libFuzzer: the trace reader (formats 1 and 2, scan blocks). It must never throw or crash on
// any input, every record it accepts must hold its invariants (indices inside the tokens and
// proposals, equal lengths, finite values), and what it accepts must survive a write and a
// second read unchanged in both layouts.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "model/trace.h"

namespace {

bool finite(const model::Vec2f& v) { return std::isfinite(v[0]) && std::isfinite(v[1]); }

bool holds_invariants(const model::Trace& t) {
  const int P = static_cast<int>(t.token_c.size()), M = static_cast<int>(t.proposals.size());
  if (!t.token_a.empty() && static_cast<int>(t.token_a.size()) != P) return false;
  if (t.j_star < -1 || t.j_star >= M || t.beta.size() != t.beta_index.size()) return false;
  for (int i : t.beta_index)
    if (i < 0 || i >= P) return false;
  for (const auto& c : t.token_c)
    if (!finite(c)) return false;
  for (const auto& p : t.proposals)
    if (!finite(p.o) || !finite(p.p) || !std::isfinite(p.s) || !(p.alpha >= 0 && p.alpha <= 1) || p.members < 0 ||
        p.members > P)
      return false;
  for (const auto& h : t.hops) {
    if (h.top_index.size() != h.top_alpha.size() || h.j_star < -1 || h.j_star >= M) return false;
    for (int j : h.top_index)
      if (j < 0 || j >= M) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const model::TraceReadResult r = model::check_traces_text(text, "fuzz.jsonl");
  for (const auto& t : r.traces)
    if (!holds_invariants(t)) __builtin_trap();
  for (auto layout : {model::TraceLayout::scan_blocks, model::TraceLayout::per_question}) {
    const model::TraceReadResult again = model::check_traces_text(model::traces_to_jsonl(r.traces, layout), "again");
    if (!again.problems.empty() || again.traces.size() != r.traces.size()) __builtin_trap();
    for (size_t i = 0; i < r.traces.size(); ++i)
      if (!(again.traces[i] == r.traces[i])) __builtin_trap();
  }
  return 0;
}
