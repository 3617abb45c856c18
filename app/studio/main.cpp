// spatiallidar-studio: the desktop debugger and annotation tool for SpatialLiDAR-QA.
// A window when there is a display; --screenshot renders the same UI headless to a PNG.
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "app/cli/args.h"
#include "app/studio/app_state.h"
#include "app/studio/runners.h"
#include "app/studio/studio_actions.h"

int main(int argc, char** argv) {
  // Seen on this project's Debian 12 machines (Mesa 22.3 llvmpipe): in this executable, which
  // also links PCL and VTK through sl_model, creating a GL context crashes inside Mesa's version
  // computation (OSMesa) or fails with GLXBadFBConfig (GLFW), while a small program linking the
  // same shared libraries does not. Pinning the version Mesa reports to what the studio uses
  // (3.3 core) avoids that path. A value set by the user is kept.
  setenv("MESA_GL_VERSION_OVERRIDE", "3.3", 0);
  try {
    app::StudioArgs args = app::parse_studio_args(argc, argv);
    if (args.help) {
      std::fputs(args.usage.c_str(), stdout);
      return 0;
    }
    app::AppState state;
    state.headless = !args.screenshot.empty();
    app::init_state(state, args);
    for (const auto& line : state.startup_log) std::fprintf(stderr, "%s\n", line.c_str());
    // A window shows what failed and lets the user open another file; a screenshot of it would
    // pass for a good render, so the headless path stops.
    if (state.headless && state.startup_failed) {
      std::fprintf(stderr, "spatiallidar-studio: not writing %s: what the command line asked for failed (above)\n",
                   args.screenshot.c_str());
      return 1;
    }
    return state.headless ? app::run_headless(state) : app::run_window(state);
  } catch (const app::UsageError& e) {
    std::fprintf(stderr, "spatiallidar-studio: %s (see --help)\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "spatiallidar-studio: %s\n", e.what());
    return 1;
  }
}
