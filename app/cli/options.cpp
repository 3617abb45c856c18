#include "app/cli/options.h"

#include "model/dataset.h"
#include "model/text.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace app {

namespace {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.15g", v);
  return buf;
}

OptionDef make(std::string name, std::string value_name, std::string help, OptionKind kind) {
  OptionDef d;
  d.name = std::move(name);
  d.value_name = std::move(value_name);
  d.help = std::move(help);
  d.kind = kind;
  return d;
}

bool in_range(const OptionDef& d, double v) {
  if (d.lo_open ? !(v > d.lo) : !(v >= d.lo)) return false;
  return d.hi_open ? v < d.hi : v <= d.hi;
}

}  // namespace

OptionDef OptionDef::with_help(std::string h, std::string value) const {
  OptionDef d = *this;
  d.help = std::move(h);
  if (!value.empty()) d.value_name = std::move(value);
  return d;
}

OptionDef OptionDef::renamed(std::string flag) const {
  OptionDef d = *this;
  d.name = std::move(flag);
  return d;
}

OptionDef OptionDef::with_choices(std::vector<std::string> subset) const {
  OptionDef d = *this;
  d.choices = std::move(subset);
  d.value_name.clear();
  for (const auto& c : d.choices) d.value_name += (d.value_name.empty() ? "" : "|") + c;
  if (d.value_name.size() > 28) d.value_name = "NAME";  // --help lists the choices after the help line
  return d;
}

std::string OptionDef::expected() const {
  switch (kind) {
    case OptionKind::text:
    case OptionKind::flag: return "";
    case OptionKind::path: return "a path";
    case OptionKind::choice: return model::join_alternatives(choices);
    case OptionKind::integer:
    case OptionKind::real: break;
  }
  const std::string what = kind == OptionKind::integer ? "an integer" : "a number";
  if (std::isinf(hi)) return what + (lo_open ? " > " : " >= ") + number_text(lo);
  if (kind == OptionKind::integer) return what + " in " + number_text(lo) + ".." + number_text(hi);
  return what + " in " + (lo_open ? "(" : "[") + number_text(lo) + ", " + number_text(hi) + (hi_open ? ")" : "]");
}

OptionDef text_option(std::string name, std::string value_name, std::string help) {
  return make(std::move(name), std::move(value_name), std::move(help), OptionKind::text);
}

OptionDef path_option(std::string name, std::string value_name, std::string help) {
  return make(std::move(name), std::move(value_name), std::move(help), OptionKind::path);
}

OptionDef int_option(std::string name, std::string value_name, std::string help, double lo, double hi) {
  OptionDef d = make(std::move(name), std::move(value_name), std::move(help), OptionKind::integer);
  d.lo = lo;
  d.hi = hi;
  return d;
}

OptionDef real_option(std::string name, std::string value_name, std::string help, double lo, double hi, bool lo_open,
                      bool hi_open) {
  OptionDef d = make(std::move(name), std::move(value_name), std::move(help), OptionKind::real);
  d.lo = lo;
  d.hi = hi;
  d.lo_open = lo_open;
  d.hi_open = hi_open;
  return d;
}

OptionDef switch_option(std::string name, std::string help) {
  return make(std::move(name), "", std::move(help), OptionKind::flag);
}

OptionDef choice_option(std::string name, std::string help, std::vector<std::string> choices) {
  OptionDef d = make(std::move(name), "", std::move(help), OptionKind::choice);
  return d.with_choices(std::move(choices));
}

std::string option_value_problem(const OptionDef& d, const std::string& value) {
  const std::string got = ", got '" + value + "'";
  switch (d.kind) {
    case OptionKind::text:
    case OptionKind::flag: return "";
    case OptionKind::path: return value.empty() ? "expected a path, got ''" : "";
    case OptionKind::choice:
      for (const auto& c : d.choices)
        if (value == c) return "";
      return "expected " + d.expected() + got;
    case OptionKind::integer: {
      char* end = nullptr;
      errno = 0;
      const long long v = std::strtoll(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || errno == ERANGE || !in_range(d, static_cast<double>(v)))
        return "expected " + d.expected() + got;
      return "";
    }
    case OptionKind::real: {
      char* end = nullptr;
      const double v = std::strtod(value.c_str(), &end);
      // A range excludes infinity and NaN (1e999 parses to infinity).
      if (value.empty() || *end != '\0' || !std::isfinite(v) || !in_range(d, v)) return "expected " + d.expected() + got;
      return "";
    }
  }
  return "";
}

namespace opt {

const OptionDef dataroot = path_option("dataroot", "DIR", "dataset root (nuScenes: holds the version folder, e.g. v1.0-mini/)");
const OptionDef version = text_option("version", "V", "nuScenes table folder; found by itself when the dataroot holds one");
const OptionDef format = choice_option("format", "dataset layout (default nuscenes)", model::format_names());
const OptionDef qa = path_option("qa", "FILE", "QA records (JSONL, docs/qa_rules.md)");
const OptionDef checkpoint = path_option("checkpoint", "FILE", "model checkpoint (default: the shipped model)");
const OptionDef traces = path_option("traces", "FILE", "traces JSONL (docs/traces.md)");
const OptionDef out = path_option("out", "FILE", "the file to write");
const OptionDef md = path_option("md", "FILE", "the tables as Markdown");
const OptionDef split = choice_option("split", "which records or keyframes", {"val", "train", "all"});
const OptionDef threads = int_option("threads", "N", "worker threads", 1, 1024);
const OptionDef limit = int_option("limit", "N", "at most N records (0 = all)", 0, 1e9);
const OptionDef seed = int_option("seed", "S", "random seed", 0, kNoUpperBound);
const OptionDef jobs = int_option("jobs", "N", "worker threads (default 1)", 1, 256);
const OptionDef shard = text_option("shard", "i/n", "only the i-th (0-based) of n contiguous blocks");
const OptionDef sample = text_option("sample", "TOKEN", "the keyframe's sample token");
const OptionDef epochs = int_option("epochs", "N", "passes over the data", 1, 1000000);
const OptionDef max_steps = int_option("max-steps", "N", "stop after N optimiser steps (0 = no cap)", 0, kNoUpperBound);
const OptionDef time_budget =
    real_option("time-budget", "SECONDS", "stop after this many seconds (0 = no limit)", 0, kNoUpperBound);
const OptionDef log = path_option("log", "FILE", "progress log (default <out>.log)");
const OptionDef config = text_option("config", "NAME", "network config: default, tiny or a cfg.json");
const OptionDef tiny = switch_option("tiny", "the tiny config (same as --config tiny)");
const OptionDef quiet = switch_option("quiet", "no progress output");

}  // namespace opt

}  // namespace app
