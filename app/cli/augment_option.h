// --augment, as `train` and `pretrain-encoder` take it: the option and its parsed value.
#pragma once

#include <stdexcept>
#include <string>

#include "app/cli/args.h"
#include "model/net/augment.h"

namespace app {

inline OptionDef augment_option(std::string help) {
  return text_option("augment", "SPEC", "point augmentation (on, or dropout=,jitter=,scale=lo:hi,offset=,thin=p:n): " + help);
}

// The augmentation --augment asks for; off without the flag. A bad SPEC is a usage error.
inline model::PointAugment augment_from(const Args& a) {
  if (!a.has("augment")) return {};
  try {
    return model::parse_point_augment(a.required("augment"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--augment: ") + e.what());
  }
}

}  // namespace app
