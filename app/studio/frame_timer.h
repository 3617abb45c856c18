// Frame-time statistics for --bench-frames: median, 90th percentile and mean in ms.
#pragma once

#include <string>
#include <vector>

namespace app {

struct FrameTimes {
  double median = 0, p90 = 0, mean = 0, max = 0;
  int frames = 0;
};

FrameTimes summarize_frame_times(std::vector<double> ms);
// CPU time of this process (all threads) in ms: with LP_NUM_THREADS=0 llvmpipe rasterises on
// the calling thread, so this is the frame's cost even when other processes share the cores.
double process_cpu_ms();

// "frames 200  median 7.91 ms  p90 8.40 ms  mean 8.02 ms  max 12.3 ms"
std::string format_frame_times(const FrameTimes& t);

}  // namespace app
