// Small helpers shared by the JSONL readers and writers of model/ (no JSON types here).
#pragma once

#include <string>
#include <vector>

namespace model {

// Reads a whole text file, or into lines; throws std::runtime_error naming the file when it
// cannot be read (model/input_file.h: not a regular file, too large, ...).
std::string read_text_file(const std::string& path);
std::vector<std::string> read_lines(const std::string& path);
// write_output(path, content) with no inputs to check against (model/output_file.h).
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace model
