#include "model/analysis/triage_table.h"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <stdexcept>

namespace model {

namespace {

std::string lower(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return s;
}

// A sortable key: missing (sorts last), then a number, then a string.
struct Key {
  bool present = false;
  double num = 0;
  std::string str;
};

Key number(double v) { return Key{true, v, {}}; }
Key text(const std::string& s) { return Key{true, 0, s}; }
Key maybe(const std::optional<double>& v) { return v ? number(*v) : Key{}; }
Key maybe(const std::optional<bool>& v) { return v ? number(*v ? 1 : 0) : Key{}; }

Key key_of(const TriageRow& r, const TriageRow* b, TriageColumn c) {
  switch (c) {
    case TriageColumn::record: return number(r.record);
    case TriageColumn::id: return text(r.id);
    case TriageColumn::task: return number(static_cast<int>(r.task));
    case TriageColumn::relations: return text(r.relations_text);
    case TriageColumn::cls: return r.cls.empty() ? Key{} : text(r.cls);
    case TriageColumn::distance: return maybe(r.metrics.distance_from_ego);
    case TriageColumn::error: return maybe(r.metrics.error_m);
    case TriageColumn::hit_05:
    case TriageColumn::hit_1:
    case TriageColumn::hit_2: {
      if (!r.metrics.error_m) return Key{};
      int k = c == TriageColumn::hit_05 ? 0 : c == TriageColumn::hit_1 ? 1 : 2;
      return number(r.metrics.hit[k] ? 1 : 0);
    }
    case TriageColumn::class_correct: return maybe(r.metrics.class_correct);
    case TriageColumn::label: return number(static_cast<int>(r.label));
    case TriageColumn::failure: return number(static_cast<int>(r.failure.loc));
    case TriageColumn::error_b: return b ? maybe(b->metrics.error_m) : Key{};
    case TriageColumn::error_diff: return b ? maybe(error_difference(r, *b)) : Key{};
  }
  return Key{};
}

// -1, 0, 1 between two present keys.
int compare(const Key& a, const Key& b) {
  if (a.num != b.num) return a.num < b.num ? -1 : 1;
  return a.str.compare(b.str) < 0 ? -1 : a.str == b.str ? 0 : 1;
}

}  // namespace

const char* triage_column_name(TriageColumn c) {
  static constexpr const char* kNames[kNumTriageColumns] = {
      "#",        "id",    "task",  "relations", "class",        "distance (m)",    "error (m)", "@0.5",
      "@1",       "@2",    "class ok", "label",   "failure",      "error B (m)",     "B - A (m)"};
  return kNames[static_cast<int>(c)];
}

TriageRow make_triage_row(int record_index, const QaRecord& record, const Trace* trace, const Box* target_box,
                          LabelStatus label, const std::string& label_note) {
  TriageRow row;
  row.record = record_index;
  row.id = record.id;
  row.task = record.task;
  row.relations = record.relations;
  for (size_t i = 0; i < record.relations.size(); ++i)
    row.relations_text += (i ? ", " : "") + record.relations[i];
  if (record.target) row.cls = record.target->cls;
  row.metrics = compute_query_metrics(record, trace);
  if (trace) row.failure = classify_failure(record, *trace, target_box);
  row.label = label;
  std::string all = record.id + "\n" + record.question + "\n" + record.answer + "\n" + row.cls + "\n" + label_note;
  if (trace) all += "\n" + trace->answer_text;
  row.search_text = lower(all);
  return row;
}

std::unordered_map<std::string, const Trace*> index_traces(const std::vector<Trace>& traces) {
  std::unordered_map<std::string, const Trace*> by_id;
  for (const Trace& t : traces)
    if (!by_id.emplace(t.qa_id, &t).second)
      throw std::runtime_error("traces: field 'qa_id': expected one trace per query, got two for '" + t.qa_id + "'");
  return by_id;
}

std::optional<double> error_difference(const TriageRow& a, const TriageRow& b) {
  if (!a.metrics.error_m || !b.metrics.error_m) return std::nullopt;
  return *b.metrics.error_m - *a.metrics.error_m;
}

bool row_matches(const TriageRow& row, const TriageFilter& f, const TriageRow* b) {
  if (f.comparison != Comparison::any) {
    if (!b || !row.metrics.correct || !b->metrics.correct) return false;
    const bool want_a = f.comparison == Comparison::a_right_b_wrong;
    if (*row.metrics.correct != want_a || *b->metrics.correct == want_a) return false;
  }
  if (f.difference_range) {
    const auto d = b ? error_difference(row, *b) : std::nullopt;
    if (!d || !(*d >= f.difference_range->first && *d < f.difference_range->second)) return false;
  }
  if (f.task && row.task != *f.task) return false;
  if (f.cls && row.cls != *f.cls) return false;
  if (f.relation && std::find(row.relations.begin(), row.relations.end(), *f.relation) == row.relations.end())
    return false;
  if (f.correctness != Correctness::any) {
    if (!row.metrics.correct) return false;
    if (*row.metrics.correct != (f.correctness == Correctness::correct)) return false;
  }
  if (f.error_above && !(row.metrics.error_m && *row.metrics.error_m > *f.error_above)) return false;
  if (f.error_range) {
    if (!row.metrics.error_m) return false;
    double e = *row.metrics.error_m;
    if (!(e >= f.error_range->first && e < f.error_range->second)) return false;
  }
  if (f.label && row.label != *f.label) return false;
  if (f.failure && row.failure.loc != *f.failure) return false;
  if (f.class_miss_only && !row.failure.class_miss) return false;
  if (!f.text.empty()) {
    std::istringstream words(lower(f.text));
    std::string w;
    while (words >> w)
      if (row.search_text.find(w) == std::string::npos) return false;
  }
  return true;
}

std::vector<int> triage_view(const std::vector<TriageRow>& rows, const TriageFilter& filter, const TriageSort& sort,
                             const std::vector<TriageRow>* rows_b) {
  if (rows_b && rows_b->size() != rows.size())
    throw std::logic_error("triage_view: side B has " + std::to_string(rows_b->size()) + " rows, side A " +
                           std::to_string(rows.size()));
  auto b_of = [&](size_t i) { return rows_b ? &(*rows_b)[i] : nullptr; };
  std::vector<int> out;
  for (size_t i = 0; i < rows.size(); ++i)
    if (row_matches(rows[i], filter, b_of(i))) out.push_back(static_cast<int>(i));
  std::vector<Key> keys(rows.size());
  for (int i : out) keys[i] = key_of(rows[i], b_of(size_t(i)), sort.column);
  std::stable_sort(out.begin(), out.end(), [&](int a, int b) {
    const Key &ka = keys[a], &kb = keys[b];
    if (ka.present != kb.present) return ka.present;
    if (!ka.present) return false;
    int c = compare(ka, kb);
    return sort.ascending ? c < 0 : c > 0;
  });
  return out;
}

}  // namespace model
