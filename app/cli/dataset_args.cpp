#include "app/cli/dataset_args.h"

namespace app {

model::LoadOptions dataset_options(const Args& args) {
  model::LoadOptions lo;
  lo.dataroot = args.required("dataroot");
  lo.format = model::parse_format(args.get("format", "nuscenes"));
  lo.version = args.get("version", "");
  return lo;
}

std::vector<OptionDef> dataset_option_defs(const OptionDef& dataroot, const OptionDef& format) {
  return {dataroot, format, opt::version};
}

std::vector<OptionDef> joined(std::vector<OptionDef> first, const std::vector<OptionDef>& rest) {
  first.insert(first.end(), rest.begin(), rest.end());
  return first;
}

std::string net_config_name(const Args& args) { return args.has("tiny") ? "tiny" : args.get("config", "default"); }

}  // namespace app
