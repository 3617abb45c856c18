// What one answered query exposes (docs/traces.md): the record the viewer draws.
// The network writes it; the debugger and the figures only read it. docs/traces.md is the
// public description of the file format (versions 1 and 2, scan blocks, hops).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "model/output_file.h"

namespace model {

using Vec2f = std::array<float, 2>;

// The newest trace format this code reads and writes. A record without `format` is version 1.
constexpr int kTraceFormat = 2;

struct TraceProposal {
  Vec2f o{};         // seed o_j (xy of the seed point token)
  Vec2f p{};         // centre p_j = sum_i w_ij c_i
  float s = 0;       // score s_j = q k_j / sqrt(d_attn)
  float alpha = 0;   // softmax(s)_j
  int members = 0;   // |N(j)|
};

// The PRL parameters the trace was made with (docs/model.md).
struct PrlParams {
  float r_agg = 0;  // m, radius of N(j) and N_ref
  float r_nms = 0;  // m, NMS radius between seeds
  int M = 0;        // maximum number of proposals
  float seed_min_fg = 0;  // foreground seed gate (docs/model.md); 0 = seeds from every token
  bool seed_objectness = false;  // objectness seed gate (docs/model.md)
};

// One retrieval hop of a multi-hop answer (reference, intermediate, then target).
struct TraceHop {
  std::string role;                 // e.g. "reference", "intermediate", "target"; may be ""
  std::vector<int> top_index;       // the k proposals with the highest alpha at this hop, best first
  std::vector<float> top_alpha;     // their alpha_j, same length
  int j_star = -1;                  // the proposal this hop retrieved, -1 where none
  std::optional<Vec2f> p_hat;       // the hop's refined coordinate
};

struct Trace {
  std::string qa_id, model, variant;
  std::string answer_text;               // generated text, "<loc>" where PRL ran
  std::optional<std::string> pred_class;
  std::optional<Vec2f> pred_xy;          // p^
  std::vector<Vec2f> token_c;            // c_i of the P point tokens (BEV)
  std::vector<float> token_a;            // a_i, proposal score per point token (P, or empty)
  std::vector<TraceProposal> proposals;  // M entries, seed order
  int j_star = -1;                       // argmax_j s_j; -1 where PRL did not run
  std::optional<Vec2f> p_coarse;         // p~
  std::vector<int> beta_index;           // indices into token_c of N_ref
  std::vector<float> beta;               // beta_i, same length as beta_index
  bool fallback = false;                 // true where p~ was kept (N_ref too small)
  double encoder_ms = 0, lm_ms = 0, prl_ms = 0;
  // Format 2 additions (absent in version 1 files).
  std::string sample_token;              // the scan the tokens came from; "" unknown
  std::optional<PrlParams> prl;
  std::vector<TraceHop> hops;            // empty: single retrieval (or none)
  // A learned offset the model added to its refined coordinate: pred_xy includes it, so the
  // refinement alone gave pred_xy - offset (prl_keype_offset; absent for the paper's variants).
  std::optional<Vec2f> offset;
};

bool operator==(const TraceHop& a, const TraceHop& b);
bool operator==(const Trace& a, const Trace& b);

// One problem in a trace file: `where` is "path:line", `field` a JSON path into the record
// ("proposals[3].alpha"), `expected` what a valid record holds there.
struct TraceProblem {
  std::string where, field, expected;
  std::string message() const { return where + ": " + field + ": " + expected; }
};

struct TraceReadResult {
  std::vector<Trace> traces;        // the records without problems, file order
  std::vector<int> lines;           // the 1-based line of each trace
  std::vector<TraceProblem> problems;
};

// How a file lays out the per-scan data.
enum class TraceLayout {
  scan_blocks,   // each scan's tokens and proposal geometry once, question records refer to it
  per_question,  // every record self-contained (what an expanded scan-block file holds)
};

// --- reading (model/trace_read.cpp): versions 1 and 2, every problem collected ---
TraceReadResult check_traces_text(const std::string& text, const std::string& path);
TraceReadResult check_traces_file(const std::string& path);
// Throws std::runtime_error with the first problem's message.
std::vector<Trace> read_traces_jsonl(const std::string& path);
std::vector<Trace> read_traces_text(const std::string& text, const std::string& path);
// One self-contained record (version 1, or 2 without a scan reference). Throws naming `where`.
Trace trace_from_json_line(const std::string& line, const std::string& where);

// Where one record sits in its file: the byte offset and length of its line (without the
// newline) and its 1-based line number. length 0: no such line.
struct TraceLineRef {
  uint64_t offset = 0;
  uint64_t length = 0;
  int line = 0;
};
// Reads a trace file one line at a time and calls on_trace(trace, question line, scan block
// line) for each question record (the block ref has length 0 for a self-contained record).
// Memory holds the scan blocks and one record, whatever the file's size. Checks every record as
// check_traces_file does and throws std::runtime_error with the first problem's message.
void for_each_trace_in_file(const std::string& path,
                            const std::function<void(Trace&&, const TraceLineRef&, const TraceLineRef&)>& on_trace);
// The trace of one question record, from its line and its scan block's line alone. Throws
// std::runtime_error naming the file and line when they no longer hold what was indexed.
Trace read_trace_at(const std::string& path, const TraceLineRef& question, const TraceLineRef& block);

// --- writing (model/trace.cpp): version 2, floats as the shortest float32 round trip ---
std::string trace_to_json_line(const Trace& t);  // self-contained record, no newline
std::string traces_to_jsonl(const std::vector<Trace>& traces, TraceLayout layout = TraceLayout::scan_blocks);
void write_traces_jsonl(const std::string& path, const std::vector<Trace>& traces,
                        TraceLayout layout = TraceLayout::scan_blocks);

// Appends traces one by one; in the scan-block layout it keeps the traces of the current scan
// until a trace of another scan (or the end) comes, then writes that scan's block once and its
// question records. Written to a file, memory holds one scan's traces, whatever the count.
class TraceWriter {
 public:
  // In memory: text() returns the file's content.
  explicit TraceWriter(TraceLayout layout = TraceLayout::scan_blocks) : layout_(layout) {}
  // Streamed to `path` (model/output_file.h: checked against `inputs`, in place on commit()).
  TraceWriter(const std::string& path, const std::vector<std::string>& inputs,
              TraceLayout layout = TraceLayout::scan_blocks);
  void add(const Trace& t);
  // Writes out what is pending; the in-memory text is complete after this.
  const std::string& text();
  // Streamed form: writes out what is pending and puts the file in place.
  void commit();

 private:
  void flush_scan();
  void drain();
  TraceLayout layout_;
  std::optional<OutputFile> file_;
  std::string text_;
  std::vector<Trace> pending_;  // traces of one scan, sharing tokens and proposal geometry
  std::set<std::string> used_ids_;
};

}  // namespace model
