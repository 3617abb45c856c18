// What a command may read: a regular file, or a FIFO (a shell's `<(...)`). A folder, a device
// or a socket named as an input is refused with its path and kind, before anything opens it,
// so `--qa /dev/zero` is an error instead of a read that never ends.
#pragma once

#include <string>
#include <sys/types.h>

namespace model {

// "" when `path` can be read as an input file, else "<path>: is <kind>, expected <what>".
// A missing path gives "" too: the caller's open names it.
std::string input_problem(const std::string& path, const std::string& what = "a file");

// The whole of an input file (text or binary). Throws model::DataError naming the path: not
// an input (input_problem), cannot be opened (with the system's reason), or a read error.
std::string read_file(const std::string& path);

// "a folder", "a FIFO", "a character device", ... for a stat() mode.
const char* file_kind_name(mode_t mode);

}  // namespace model
