// Input kinds: see input_file.h.
#include "model/input_file.h"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

#include "model/dataset.h"

namespace model {

const char* file_kind_name(mode_t mode) {
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISREG(mode)) return "a regular file";
  return "not a regular file";
}

std::string input_problem(const std::string& path, const std::string& what) {
  struct stat s{};
  if (::stat(path.c_str(), &s) != 0) return "";
  if (S_ISREG(s.st_mode) || S_ISFIFO(s.st_mode)) return "";
  return path + ": is " + file_kind_name(s.st_mode) + ", expected " + what;
}

std::string read_file(const std::string& path) {
  if (const std::string p = input_problem(path); !p.empty()) throw DataError(p);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw DataError(path + ": cannot open file (" + std::strerror(errno) + ")");
  std::string data;
  struct stat st{};
  if (::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode)) data.reserve(static_cast<size_t>(st.st_size));
  char chunk[1 << 16];  // a FIFO has no size: read until its end
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) data.append(chunk, static_cast<size_t>(in.gcount()));
  if (in.bad()) throw DataError(path + ": read error");
  return data;
}

}  // namespace model
