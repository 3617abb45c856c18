// The dataset flags every `spatiallidar` subcommand shares: --dataroot, --format, --version.
#pragma once

#include "app/cli/args.h"
#include "model/dataset.h"

namespace app {

// LoadOptions from --dataroot (required), --format (default nuscenes) and --version (optional),
// for a command whose options hold opt::dataroot, opt::format and opt::version. Throws
// UsageError when --dataroot is missing.
model::LoadOptions dataset_options(const Args& args);

// The network config a training command names: "tiny" for --tiny, else --config (a name or a
// cfg.json), else "default"; for model::load_config.
std::string net_config_name(const Args& args);

}  // namespace app
