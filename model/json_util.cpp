#include "model/json_util.h"

#include "model/input_file.h"
#include "model/output_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace model {

std::vector<std::string> read_lines(const std::string& path) {
  if (const std::string p = input_problem(path); !p.empty()) throw std::runtime_error(p);
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open (" + std::strerror(errno) + ")");
  std::vector<std::string> lines;
  std::string line;
  while (std::getline(in, line)) lines.push_back(std::move(line));
  if (in.bad()) throw std::runtime_error(path + ": read error");
  return lines;
}

void write_file_atomically(const std::string& path, const std::string& content) { write_output(path, content); }

}  // namespace model
