// The PRL radii (docs/model.md) for code that draws or measures a trace without the
// checkpoint's configuration at hand: N(j) and N_ref gather the point tokens within kPrlRAgg of
// a proposal centre, and NMS suppresses seeds within kPrlRNms of a stronger one. The network's
// own values are in model/net/config.h and default to these.
#pragma once

namespace model {

constexpr double kPrlRAgg = 2.5;  // metres
constexpr double kPrlRNms = 2.0;  // metres

}  // namespace model
