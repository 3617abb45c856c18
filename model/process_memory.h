// How much memory this process holds: VmRSS (resident now) and VmHWM (its peak) from
// /proc/self/status, in MB; 0 where the line is missing. eval's report and the studio's
// first-frame readout (SL_REPORT_MEMORY) both read it here.
#pragma once

namespace model {

struct ResidentMemory {
  double rss_mb = 0, peak_mb = 0;
};
ResidentMemory resident_memory();

}  // namespace model
