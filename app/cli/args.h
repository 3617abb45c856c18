// The command line of one `spatiallidar` subcommand (or of the studio), parsed by CLI11 against
// the command's option definitions (app/cli/options.h): --flag value / --flag=value / --switch,
// positional arguments when the command takes them, and --help text listing every option.
// Every value is checked against its definition while parsing; what fails is a UsageError.
#pragma once

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/cli/options.h"

namespace app {

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Args {
 public:
  // `usage` (synopsis and description) is printed by --help, followed by a list of `options`.
  // `positional` names the positional arguments in that list; empty: the command takes none.
  // Throws UsageError for an unknown option, a missing value, a value its definition does not
  // accept and (without `positional`) a positional argument.
  Args(int argc, char** argv, std::string usage, std::vector<OptionDef> options, std::string positional = "");

  bool help() const { return help_; }
  // The whole --help text: the usage, then each option with its help line and accepted values.
  const std::string& usage() const { return usage_; }
  // --help was given: prints the usage on stdout and returns true (the command then exits 0).
  bool answered_help() const;

  // `flag` is the name without "--" and must be one of the command's options (std::logic_error
  // otherwise: a command asking for a flag it did not define is a programming error).
  bool has(const std::string& flag) const;
  std::string get(const std::string& flag, const std::string& fallback) const;
  std::string required(const std::string& flag) const;  // throws UsageError when missing
  std::optional<std::string> maybe(const std::string& flag) const;
  long get_int(const std::string& flag, long fallback) const;  // an integer option
  double get_double(const std::string& flag, double fallback) const;  // a real option
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  const OptionDef& def(const std::string& flag, const char* getter) const;

  std::vector<OptionDef> options_;
  std::string usage_;
  bool help_ = false;
  std::map<std::string, std::string> values_;  // given options (a switch: "")
  std::vector<std::string> positional_;
};

}  // namespace app
