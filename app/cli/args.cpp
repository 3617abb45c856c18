#include "app/cli/args.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include <CLI/CLI.hpp>

namespace app {

namespace {

// "--threads N", "--split val|train|all", "--quiet": the flag as --help shows it.
std::string flag_text(const OptionDef& d) {
  return "--" + d.name + (d.value_name.empty() ? "" : " " + d.value_name);
}

// The option list of --help: each flag with its help line and, for a number, its range (kept
// on one line); help wrapped at 100 columns, a flag too long for the column on a line of its own.
std::string options_text(const std::vector<OptionDef>& options) {
  size_t width = 6;  // "--help"
  for (const auto& d : options) width = std::max(width, flag_text(d).size());
  width = std::min<size_t>(width, 24);
  const size_t indent = 2 + width + 2, columns = 100;
  std::string s = "\noptions:\n";
  auto line = [&](const std::string& flag, const std::string& help, const std::string& range) {
    std::vector<std::string> units;  // what may not be broken across lines
    for (size_t i = 0; i < help.size();) {
      const size_t sp = std::min(help.find(' ', i), help.size());
      units.push_back(help.substr(i, sp - i));
      i = sp + 1;
    }
    if (!range.empty()) {
      if (!units.empty()) units.back() += ";";
      units.push_back(range);
    }
    s += "  " + flag;
    s += flag.size() > width ? "\n" + std::string(indent, ' ') : std::string(width - flag.size() + 2, ' ');
    size_t col = indent;
    for (const auto& u : units) {
      if (col > indent && col + 1 + u.size() > columns) {
        s += "\n" + std::string(indent, ' ');
        col = indent;
      } else if (col > indent) {
        s += ' ';
        ++col;
      }
      s += u;
      col += u.size();
    }
    s += "\n";
  };
  for (const auto& d : options) {
    if (d.kind == OptionKind::integer || d.kind == OptionKind::real) line(flag_text(d), d.help, d.expected());
    else if (d.kind == OptionKind::choice && d.value_name.find('|') == std::string::npos)
      line(flag_text(d), d.help + "; " + d.expected(), "");  // too many to show as the value
    else line(flag_text(d), d.help, "");
  }
  line("--help", "print this help and exit", "");
  return s;
}

}  // namespace

Args::Args(int argc, char** argv, std::string usage, std::vector<OptionDef> options, std::string positional)
    : options_(std::move(options)) {
  usage_ = std::move(usage) + options_text(options_);
  const std::vector<std::string> args(argv, argv + argc);
  help_ = std::any_of(args.begin(), args.end(), [](const std::string& a) { return a == "--help" || a == "-h"; });
  if (help_) return;
  // CLI11 reports a value missing at the end as "N required TEXT missing"; say it plainly.
  if (!args.empty() && args.back().rfind("--", 0) == 0)
    for (const auto& d : options_)
      if (args.back() == "--" + d.name && d.kind != OptionKind::flag) throw UsageError("--" + d.name + " needs a value");

  CLI::App app;
  app.set_help_flag();  // --help is answered above, before any value is checked
  app.allow_extras();   // unknown options and stray arguments are named below
  std::map<std::string, std::string> bound;
  for (const OptionDef& d : options_) {
    const std::string flag = "--" + d.name;
    if (d.kind == OptionKind::flag) {
      app.add_flag(flag, d.help);
      continue;
    }
    app.add_option(flag, bound[d.name], d.help)
        ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)  // a repeated flag: the last value counts
        ->check(CLI::Validator([d](std::string& value) { return option_value_problem(d, value); }, d.expected()));
  }
  if (!positional.empty()) app.add_option(positional, positional_, "positional arguments");
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 consumes from the back
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw UsageError(e.what());
  }
  for (const std::string& r : app.remaining()) {
    if (r == "--") continue;
    if (r.size() > 1 && r[0] == '-') throw UsageError("unknown option " + r.substr(0, r.find('=')));
    throw UsageError("unexpected argument '" + r + "'");
  }
  for (const OptionDef& d : options_)
    if (app.get_option("--" + d.name)->count() > 0) values_[d.name] = bound[d.name];
}

const OptionDef& Args::def(const std::string& flag, const char* getter) const {
  for (const auto& d : options_)
    if (d.name == flag) return d;
  throw std::logic_error(std::string("Args::") + getter + ": --" + flag + " is not an option of this command");
}

bool Args::has(const std::string& flag) const {
  def(flag, "has");
  return values_.count(flag) != 0;
}

std::string Args::get(const std::string& flag, const std::string& fallback) const {
  return maybe(flag).value_or(fallback);
}

std::optional<std::string> Args::maybe(const std::string& flag) const {
  def(flag, "get");
  auto it = values_.find(flag);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Args::required(const std::string& flag) const {
  auto v = maybe(flag);
  if (!v) throw UsageError("missing --" + flag);
  return *v;
}

long Args::get_int(const std::string& flag, long fallback) const {
  if (def(flag, "get_int").kind != OptionKind::integer)
    throw std::logic_error("Args::get_int: --" + flag + " is not an integer option");
  auto v = maybe(flag);
  return v ? std::strtol(v->c_str(), nullptr, 10) : fallback;  // checked while parsing
}

double Args::get_double(const std::string& flag, double fallback) const {
  const OptionKind k = def(flag, "get_double").kind;
  if (k != OptionKind::real && k != OptionKind::integer)
    throw std::logic_error("Args::get_double: --" + flag + " is not a number option");
  auto v = maybe(flag);
  return v ? std::strtod(v->c_str(), nullptr) : fallback;
}

bool Args::answered_help() const {
  if (help_) std::printf("%s", usage_.c_str());
  return help_;
}

}  // namespace app
