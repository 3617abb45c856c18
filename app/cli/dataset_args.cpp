#include "app/cli/dataset_args.h"

namespace app {

model::LoadOptions dataset_options(const Args& args) {
  model::LoadOptions lo;
  lo.dataroot = args.required("dataroot");
  lo.format = model::parse_format(args.get("format", "nuscenes"));
  lo.version = args.get("version", "");
  return lo;
}

std::string net_config_name(const Args& args) { return args.has("tiny") ? "tiny" : args.get("config", "default"); }

}  // namespace app
