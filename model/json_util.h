// Small helpers shared by the JSONL readers and writers of model/ (no JSON types here).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace model {

// The lines of a file (model::read_file: throws DataError naming the file when it cannot be read).
std::vector<std::string> read_lines(const std::string& path);
// The lines of `text` split at '\n' (no empty last line after a final newline), as views into it.
std::vector<std::string_view> split_lines(std::string_view text);

}  // namespace model
