#include "model/json_util.h"

#include "model/input_file.h"
#include "model/output_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace model {

std::string read_text_file(const std::string& path) {
  if (const std::string p = input_problem(path); !p.empty()) throw std::runtime_error(p);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  std::ostringstream text;
  text << in.rdbuf();  // an empty file sets text's failbit, which is no error
  if (in.bad()) throw std::runtime_error(path + ": read error");
  return text.str();
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  for (size_t begin = 0; begin < text.size();) {
    size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    lines.push_back(text.substr(begin, end - begin));
    begin = end + 1;
  }
  return lines;
}

std::vector<std::string> read_lines(const std::string& path) {
  const std::string text = read_text_file(path);
  std::vector<std::string> lines;
  for (std::string_view l : split_lines(text)) lines.emplace_back(l);
  return lines;
}

void write_file_atomically(const std::string& path, const std::string& content) { write_output(path, content); }

}  // namespace model
