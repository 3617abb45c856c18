// Small helpers shared by the JSONL readers and writers of model/ (no JSON types here).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace model {

// Reads a whole text file, or into lines; throws std::runtime_error naming the file when it
// cannot be read (model/input_file.h: not a regular file, too large, ...).
std::string read_text_file(const std::string& path);
std::vector<std::string> read_lines(const std::string& path);
// The lines of `text` split at '\n' (no empty last line after a final newline), as views into it.
std::vector<std::string_view> split_lines(std::string_view text);
// write_output(path, content) with no inputs to check against (model/output_file.h).
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace model
