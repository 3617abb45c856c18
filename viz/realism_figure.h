// The realism figure: four plots of a real world against the simulated band (points per
// ring, height and intensity histograms, points per object against distance). Only
// statistics are drawn, never the points of either world.
#pragma once

#include "model/analysis/realism.h"
#include "viz/figure.h"

namespace viz {

Figure build_realism_figure(const model::RealismReport& report, int width = 1400, int height = 1000,
                            const std::string& title = "");

}  // namespace viz
