// A small command-line parser shared by every `spatiallidar` subcommand:
// --flag value / --flag=value / --switch, positional arguments, and --help text.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace app {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // `usage` is printed by --help. `switches` are flags that take no value.
  Args(int argc, char** argv, std::string usage, std::set<std::string> switches = {});

  bool help() const { return help_; }
  const std::string& usage() const { return usage_; }
  // --help was given: prints the usage on stdout and returns true (the command then exits 0).
  bool answered_help() const;

  bool has(const std::string& flag) const;  // flag without "--"
  std::string get(const std::string& flag, const std::string& fallback) const;
  std::string required(const std::string& flag) const;  // throws UsageError when missing
  std::optional<std::string> maybe(const std::string& flag) const;
  long get_int(const std::string& flag, long fallback) const;  // throws UsageError when not a number
  double get_double(const std::string& flag, double fallback) const;
  const std::vector<std::string>& positional() const { return positional_; }

  // Throws UsageError naming the first flag that was given but is not in `known`.
  void reject_unknown(const std::set<std::string>& known) const;
  // Throws UsageError naming the first positional argument, for commands that take none.
  void reject_positional() const;

 private:
  std::string usage_;
  bool help_ = false;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

}  // namespace app
