// The dataset flags every `spatiallidar` subcommand shares: --dataroot, --format, --version.
#pragma once

#include <vector>

#include "app/cli/args.h"
#include "app/cli/options.h"
#include "model/dataset.h"

namespace app {

// LoadOptions from --dataroot (required), --format (default nuscenes) and --version (optional),
// for a command whose options include dataset_option_defs() (below). Throws
// UsageError when --dataroot is missing.
model::LoadOptions dataset_options(const Args& args);

// The definitions dataset_options() reads, in the order --help lists them: --dataroot, --format,
// --version. A command that says what its dataroot is for, or reads fewer layouts, passes its
// own variant of opt::dataroot (with_help) or opt::format (with_choices); flags and kinds stay.
std::vector<OptionDef> dataset_option_defs(const OptionDef& dataroot = opt::dataroot,
                                           const OptionDef& format = opt::format);

// `first`, then `rest`: a command's option list made of a shared group and its own options.
std::vector<OptionDef> joined(std::vector<OptionDef> first, const std::vector<OptionDef>& rest);

// The network config a training command names: "tiny" for --tiny, else --config (a name or a
// cfg.json), else "default"; for model::load_config.
std::string net_config_name(const Args& args);

}  // namespace app
