// viz::export_vtp for programs: forwards to libspatiallidar_vtp.so (vtp_module.cpp), loaded
// on the first export, so linking sl_viz_vtp does not make a program map VTK.
#include <stdexcept>
#include <string>

#include "model/io/module_loader.h"
#include "viz/vtp_export.h"

namespace viz {

VtpStats export_vtp(const std::string& path, const model::Scene& scene, const model::Trace* trace) {
  using ExportFn = int(const char*, const model::Scene*, const model::Trace*, VtpStats*, std::string*);
  static ExportFn* const fn = reinterpret_cast<ExportFn*>(
      model::io::module_symbol("libspatiallidar_vtp.so", "VTK .vtp export", "sl_vtp_export"));
  VtpStats stats;
  std::string error;
  if (fn(path.c_str(), &scene, trace, &stats, &error) != 0) throw std::runtime_error(error);
  return stats;
}

}  // namespace viz
