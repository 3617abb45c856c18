// Small text helpers shared by messages of the library and the programs.
#pragma once

#include <string>
#include <vector>

namespace model {

// "a", "a or b", "a, b or c": the alternatives an error message says were expected.
inline std::string join_alternatives(const std::vector<std::string>& words) {
  std::string s;
  for (size_t i = 0; i < words.size(); ++i) s += (i == 0 ? "" : i + 1 == words.size() ? " or " : ", ") + words[i];
  return s;
}

}  // namespace model
