#include "model/qa_record.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "model/input_file.h"
#include "model/json_util.h"
#include "model/output_file.h"

namespace model {

using nlohmann::json;
using ordered = nlohmann::ordered_json;

namespace {

constexpr const char* kTaskNames[kNumTasks] = {"localization", "object_identification", "single_step",
                                               "multi_step", "maneuver"};

ordered object_json(const std::optional<QaObject>& o) {
  if (!o) return nullptr;
  return ordered{{"class", o->cls}, {"xy", {o->xy[0], o->xy[1]}}, {"annotation_token", o->annotation_token}};
}

[[noreturn]] void bad(const std::string& where, const std::string& field, const std::string& expected) {
  throw std::runtime_error(where + ": field '" + field + "': expected " + expected);
}

std::string get_string(const json& j, const char* field, const std::string& where) {
  auto it = j.find(field);
  if (it == j.end() || !it->is_string()) bad(where, field, "a string");
  return it->get<std::string>();
}

// Metres from the sensor: a LiDAR scan spans a few hundred; past this a figure or the metrics
// could not use the value.
constexpr double kMaxCoordinate = 1e4;

std::array<double, 2> get_xy(const json& j, const std::string& field, const std::string& where) {
  if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
    bad(where, field, "[x, y] numbers");
  const std::array<double, 2> xy{j[0].get<double>(), j[1].get<double>()};
  for (double v : xy)
    if (!std::isfinite(v) || std::fabs(v) > kMaxCoordinate)
      bad(where, field, "[x, y] within +-" + std::to_string(int(kMaxCoordinate)) + " m, got " + j.dump());
  return xy;
}

std::optional<QaObject> get_object(const json& j, const char* field, const std::string& where) {
  auto it = j.find(field);
  if (it == j.end() || it->is_null()) return std::nullopt;
  if (!it->is_object()) bad(where, field, "an object or null");
  QaObject o;
  o.cls = get_string(*it, "class", where + " " + field);
  o.annotation_token = get_string(*it, "annotation_token", where + " " + field);
  auto xy = it->find("xy");
  if (xy == it->end()) bad(where, std::string(field) + ".xy", "[x, y]");
  o.xy = get_xy(*xy, std::string(field) + ".xy", where);
  return o;
}

const char* const kSpecFields[] = {"id",     "dataset",  "split",        "sample_token", "lidar_path",
                                   "task",   "question", "answer",       "target",       "reference",
                                   "intermediate", "relations", "query_xy", "maneuver",  "feasible"};

}  // namespace

const char* task_name(Task t) { return kTaskNames[static_cast<int>(t)]; }

std::optional<Task> task_from_name(const std::string& name) {
  for (int i = 0; i < kNumTasks; ++i)
    if (name == kTaskNames[i]) return static_cast<Task>(i);
  return std::nullopt;
}

std::string to_json_line(const QaRecord& r) {
  ordered j;
  j["id"] = r.id;
  j["dataset"] = r.dataset;
  j["split"] = r.split;
  j["sample_token"] = r.sample_token;
  j["lidar_path"] = r.lidar_path;
  j["task"] = task_name(r.task);
  j["question"] = r.question;
  j["answer"] = r.answer;
  j["target"] = object_json(r.target);
  j["reference"] = object_json(r.reference);
  j["intermediate"] = object_json(r.intermediate);
  j["relations"] = r.relations;
  j["query_xy"] = r.query_xy ? ordered{(*r.query_xy)[0], (*r.query_xy)[1]} : ordered(nullptr);
  j["maneuver"] = r.maneuver ? ordered(*r.maneuver) : ordered(nullptr);
  j["feasible"] = r.feasible ? ordered(*r.feasible) : ordered(nullptr);
  if (!r.extra_json.empty()) {
    ordered extra = ordered::parse(r.extra_json);
    for (auto it = extra.begin(); it != extra.end(); ++it)
      if (!j.contains(it.key())) j[it.key()] = it.value();
  }
  return j.dump();
}

QaRecord qa_from_json_line(const std::string& line, const std::string& where) {
  ordered j;
  try {
    j = ordered::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(where + ": not valid JSON (" + e.what() + ")");
  }
  if (!j.is_object()) throw std::runtime_error(where + ": expected a JSON object");
  json plain = j;  // lookups below do not depend on order
  QaRecord r;
  r.id = get_string(plain, "id", where);
  if (r.id.empty()) bad(where, "id", "a non-empty string");
  const std::string at = where + " (id " + r.id + ")";
  r.dataset = get_string(plain, "dataset", at);
  r.split = get_string(plain, "split", at);
  r.sample_token = get_string(plain, "sample_token", at);
  r.lidar_path = get_string(plain, "lidar_path", at);
  std::string task = get_string(plain, "task", at);
  auto t = task_from_name(task);
  if (!t) bad(at, "task", "one of localization, object_identification, single_step, multi_step, maneuver (got '" + task + "')");
  r.task = *t;
  r.question = get_string(plain, "question", at);
  if (r.question.find_first_not_of(" \t\r\n") == std::string::npos) bad(at, "question", "a non-empty question");
  r.answer = get_string(plain, "answer", at);
  r.target = get_object(plain, "target", at);
  r.reference = get_object(plain, "reference", at);
  r.intermediate = get_object(plain, "intermediate", at);
  if (auto it = plain.find("relations"); it != plain.end() && !it->is_null()) {
    if (!it->is_array()) bad(at, "relations", "an array of strings");
    for (const auto& rel : *it) {
      if (!rel.is_string()) bad(at, "relations", "an array of strings");
      std::string s = rel.get<std::string>();
      if (s != "front" && s != "back" && s != "left" && s != "right")
        bad(at, "relations", "front/back/left/right (got '" + s + "')");
      r.relations.push_back(s);
    }
  }
  if (auto it = plain.find("query_xy"); it != plain.end() && !it->is_null()) r.query_xy = get_xy(*it, "query_xy", at);
  if (auto it = plain.find("maneuver"); it != plain.end() && !it->is_null()) {
    if (!it->is_string()) bad(at, "maneuver", "a string or null");
    r.maneuver = it->get<std::string>();
  }
  if (auto it = plain.find("feasible"); it != plain.end() && !it->is_null()) {
    if (!it->is_boolean()) bad(at, "feasible", "true, false or null");
    r.feasible = it->get<bool>();
  }
  ordered extra = ordered::object();
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const char* f : kSpecFields) known = known || it.key() == f;
    if (!known) extra[it.key()] = it.value();
  }
  if (!extra.empty()) r.extra_json = extra.dump();
  return r;
}

QaFile read_qa_file(const std::string& path) {
  QaFile f;
  f.path = path;
  f.bytes = read_file(path);
  std::unordered_map<std::string, int> line_of;  // id -> line, so a repeated id is named with both
  const std::vector<std::string_view> lines = split_lines(f.bytes);
  for (int line_no = 1; line_no <= int(lines.size()); ++line_no) {
    const std::string line(lines[size_t(line_no) - 1]);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(line_no);
    f.records.push_back(qa_from_json_line(line, where));
    f.lines.push_back(line_no);
    const auto [it, fresh] = line_of.emplace(f.records.back().id, line_no);
    if (!fresh)
      bad(where, "id", "a unique id, but '" + it->first + "' is already at line " + std::to_string(it->second));
  }
  return f;
}

std::vector<QaRecord> read_qa_jsonl(const std::string& path) { return read_qa_file(path).records; }

std::string qa_jsonl_text(const std::vector<QaRecord>& records) {
  std::string content;
  for (const auto& r : records) {
    content += to_json_line(r);
    content += '\n';
  }
  return content;
}

void write_qa_jsonl(const std::string& path, const std::vector<QaRecord>& records,
                    const std::vector<std::string>& inputs) {
  write_output(path, qa_jsonl_text(records), inputs);
}

}  // namespace model
