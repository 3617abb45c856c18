// The colour ranges the canvas uses when its colour scale is shared across samples (fixed, so
// two scans read alike); per sample, the ranges come from viz (scan_range, token_score_range).
#pragma once

#include "viz/figure_builders.h"

namespace app {

viz::ScalarRange shared_range(viz::PointColoring mode);

}  // namespace app
