// Command-line options as data: a flag's name, its help line, its kind and the values it
// accepts (a range for numbers, a list for choices). app::Args parses a command line against a
// list of these; the options that several programs take are defined once, in app::opt.
#pragma once

#include <limits>
#include <string>
#include <vector>

namespace app {

enum class OptionKind { text, path, integer, real, flag, choice };

struct OptionDef {
  std::string name;        // without "--"
  std::string value_name;  // what --help shows after the flag ("N", "FILE"); none for a switch
  std::string help;
  OptionKind kind = OptionKind::text;
  // integer and real: the accepted values; an infinite hi means no upper bound.
  double lo = 0, hi = 0;
  bool lo_open = false, hi_open = false;  // real: the bound itself is excluded
  std::vector<std::string> choices;       // choice: every accepted value

  // The same option with another help line (what the flag means to one command) and, when
  // given, another value name.
  OptionDef with_help(std::string h, std::string value = "") const;
  // The same option under another flag (--sim-format and --real-format are two --format).
  OptionDef renamed(std::string flag) const;
  // The same choice option accepting only `subset` of its values.
  OptionDef with_choices(std::vector<std::string> subset) const;
  // What a value must be, for help and errors: "an integer in 1..1024", "a number in [0, 1)",
  // "val, train or all", "a path"; empty for text and switches.
  std::string expected() const;
};

constexpr double kNoUpperBound = std::numeric_limits<double>::infinity();

OptionDef text_option(std::string name, std::string value_name, std::string help);
OptionDef path_option(std::string name, std::string value_name, std::string help);  // a non-empty value
OptionDef int_option(std::string name, std::string value_name, std::string help, double lo, double hi);
OptionDef real_option(std::string name, std::string value_name, std::string help, double lo, double hi,
                      bool lo_open = false, bool hi_open = false);
OptionDef switch_option(std::string name, std::string help);
OptionDef choice_option(std::string name, std::string help, std::vector<std::string> choices);

// The problem with `value` as a value of `d` ("expected an integer in 1..1024, got '0'"), or ""
// when it is good. Switches and text take any value.
std::string option_value_problem(const OptionDef& d, const std::string& value);

// Options shared by the `spatiallidar` commands and the studio. A command that gives one of
// them another meaning says so with with_help(); the flag, kind and range stay these.
namespace opt {
extern const OptionDef dataroot, version, format, qa, checkpoint, traces, out, md, split, threads, limit, seed,
    jobs, shard, sample, epochs, max_steps, time_budget, log, config, tiny, quiet;
}  // namespace opt

}  // namespace app
