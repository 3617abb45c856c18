// One SpatialLiDAR-QA record (docs/qa_rules.md) and its JSONL reading and writing.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace model {

enum class Task { localization, object_identification, single_step, multi_step, maneuver };
constexpr int kNumTasks = 5;

const char* task_name(Task t);                          // "single_step"
std::optional<Task> task_from_name(const std::string& name);

struct QaObject {
  std::string cls;               // class name, e.g. "truck"
  std::array<double, 2> xy{};    // true box centre, sensor frame (not quantized)
  std::string annotation_token;  // sample_annotation token / box id
};

struct QaRecord {
  std::string id;  // "<sample_token>/<task>/<k>"
  std::string dataset;  // "nuscenes" | "kitti" | "sim"
  std::string split;
  std::string sample_token;
  std::string lidar_path;
  Task task = Task::localization;
  std::string question;
  std::string answer;
  std::optional<QaObject> target, reference, intermediate;
  std::vector<std::string> relations;  // "front" | "back" | "left" | "right"
  std::optional<std::array<double, 2>> query_xy;
  std::optional<std::string> maneuver;  // "straight" | "left" | "right"
  std::optional<bool> feasible;
  std::string extra_json;  // extra fields of the line, kept verbatim as a JSON object ("" = none)
};

// One line of JSON (no trailing newline) with the spec's field order.
std::string to_json_line(const QaRecord& r);
// Parses one line; throws std::runtime_error naming `where` (e.g. "qa.jsonl:12") and the field.
QaRecord qa_from_json_line(const std::string& line, const std::string& where);
// A QA file read once: its bytes (what an annotation journal is tied to) and its records, each
// with the line it came from. The studio's records and its label store come from one of these,
// so they cannot see two versions of a file that changes while it is opened.
struct QaFile {
  std::string path;
  std::string bytes;
  std::vector<QaRecord> records;
  std::vector<int> lines;  // 1-based line of records[i]
};
// Reads and parses a whole file; throws naming the file and line of the first bad record, or
// of an id that appears twice.
QaFile read_qa_file(const std::string& path);
// read_qa_file(path).records.
std::vector<QaRecord> read_qa_jsonl(const std::string& path);
// The JSONL text of `records`, one line each.
std::string qa_jsonl_text(const std::vector<QaRecord>& records);
// Writes through model::write_output, refusing an output that is one of `inputs`; no partial
// file is ever left as if complete.
void write_qa_jsonl(const std::string& path, const std::vector<QaRecord>& records,
                    const std::vector<std::string>& inputs = {});

}  // namespace model
