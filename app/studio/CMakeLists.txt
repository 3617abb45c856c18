# app/studio: `spatiallidar-studio`, the desktop debugger and annotation tool.
#   sl_studio_core  state, actions, panels (ImGui), canvas content (viz figure data)
#   spatiallidar-studio  main + the GLFW window runner + the headless (OSMesa) runner
# One executable serves both: every GL call goes through viz's run-time table (viz/gl_api.h).
pkg_check_modules(SL_GLFW REQUIRED IMPORTED_TARGET glfw3)

add_library(sl_studio_core STATIC
  annotation_bridge.cpp
  backend_client.cpp
  bev_panel.cpp
  bev_view.cpp
  canvas_tools.cpp
  child_process.cpp
  frame_timer.cpp
  live_model.cpp
  live_source.cpp
  live_worker.cpp
  panel_annotate.cpp
  panel_canvas.cpp
  panel_files.cpp
  file_browser.cpp
  panel_live.cpp
  panel_record.cpp
  panel_toolbar.cpp
  panel_splitters.cpp
  panel_triage.cpp
  point_colouring.cpp
  recent_files.cpp
  studio_actions.cpp
  studio_live.cpp
  studio_selection.cpp
  studio_triage.cpp
  studio_args.cpp
  studio_data.cpp
  studio_ui.cpp
  ui_layout.cpp
  ui_map.cpp)
target_include_directories(sl_studio_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sl_studio_core
  PUBLIC sl_model sl_viz sl_imgui_core sl_cli_args sl_annotation
  PRIVATE nlohmann_json::nlohmann_json)
if(TARGET sl_net)
  target_link_libraries(sl_studio_core PUBLIC sl_net)
  target_compile_definitions(sl_studio_core PRIVATE SL_STUDIO_HAVE_NET)
endif()
sl_warnings(sl_studio_core)

add_executable(spatiallidar-studio main.cpp run_window.cpp run_headless.cpp ui_composer.cpp)
target_link_libraries(spatiallidar-studio PRIVATE sl_studio_core sl_imgui_gl sl_viz_headless PkgConfig::SL_GLFW)
sl_warnings(spatiallidar-studio)
