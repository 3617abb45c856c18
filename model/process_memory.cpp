#include "model/process_memory.h"

#include <fstream>
#include <string>

namespace model {

ResidentMemory resident_memory() {
  ResidentMemory m;
  std::ifstream f("/proc/self/status");
  std::string line;
  while (std::getline(f, line)) {
    if (line.rfind("VmRSS:", 0) == 0) m.rss_mb = std::stod(line.substr(6)) / 1024.0;
    if (line.rfind("VmHWM:", 0) == 0) m.peak_mb = std::stod(line.substr(6)) / 1024.0;
  }
  return m;
}

}  // namespace model
