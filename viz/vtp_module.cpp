// libspatiallidar_vtp.so: the VTK side of export_vtp (vtp_export.cpp), so only a process
// that writes a .vtp maps VTK. vtp_loader.cpp loads it.
#include <exception>
#include <string>

#include "model/io/module_loader.h"
#include "viz/vtp_export.h"

// Writes `path` and fills *stats, or returns 1 with the error message in *error.
SL_MODULE_EXPORT int sl_vtp_export(const char* path, const model::Scene* scene, const model::Trace* trace,
                                   viz::VtpStats* stats, std::string* error) {
  try {
    *stats = viz::export_vtp(path, *scene, trace);
    return 0;
  } catch (const std::exception& e) {
    *error = e.what();
    return 1;
  }
}
