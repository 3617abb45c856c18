#include "app/cli/args.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace app {

Args::Args(int argc, char** argv, std::string usage, std::set<std::string> switches)
    : usage_(std::move(usage)) {
  for (int i = 0; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      help_ = true;
      continue;
    }
    if (a.rfind("--", 0) != 0 || a.size() == 2) {
      positional_.push_back(a);
      continue;
    }
    std::string key = a.substr(2), value;
    auto eq = key.find('=');
    if (eq != std::string::npos) {
      value = key.substr(eq + 1);
      key = key.substr(0, eq);
    } else if (switches.count(key)) {
      value = "1";
    } else {
      if (i + 1 >= argc) throw UsageError("--" + key + " needs a value");
      value = argv[++i];
    }
    values_[key] = value;
  }
}

bool Args::has(const std::string& flag) const { return values_.count(flag) != 0; }

std::string Args::get(const std::string& flag, const std::string& fallback) const {
  auto it = values_.find(flag);
  return it == values_.end() ? fallback : it->second;
}

std::optional<std::string> Args::maybe(const std::string& flag) const {
  auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::required(const std::string& flag) const {
  auto it = values_.find(flag);
  if (it == values_.end()) throw UsageError("missing --" + flag);
  return it->second;
}

long Args::get_int(const std::string& flag, long fallback) const {
  auto it = values_.find(flag);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(it->second.c_str(), &end, 10);
  if (it->second.empty() || *end != '\0')
    throw UsageError("--" + flag + " expects an integer, got '" + it->second + "'");
  if (errno == ERANGE) throw UsageError("--" + flag + " " + it->second + " is out of range");
  return v;
}

double Args::get_double(const std::string& flag, double fallback) const {
  auto it = values_.find(flag);
  if (it == values_.end()) return fallback;
  char* end = nullptr;
  double v = std::strtod(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0')
    throw UsageError("--" + flag + " expects a number, got '" + it->second + "'");
  // No flag means infinity or NaN; 1e999 parses to infinity.
  if (!std::isfinite(v)) throw UsageError("--" + flag + " expects a finite number, got '" + it->second + "'");
  return v;
}

void Args::reject_unknown(const std::set<std::string>& known) const {
  for (const auto& [k, v] : values_)
    if (!known.count(k)) throw UsageError("unknown option --" + k);
}

bool Args::answered_help() const {
  if (help_) std::printf("%s", usage_.c_str());
  return help_;
}

void Args::reject_positional() const {
  if (!positional_.empty()) throw UsageError("unexpected argument '" + positional_[0] + "'");
}

}  // namespace app
