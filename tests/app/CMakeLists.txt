# tests/app: the studio. Unit tests of its UI-independent logic (CTest label "app"), the
# headless screenshot against a golden PNG and the xdotool-driven GUI test (label "gui").
add_subdirectory(annotation)
if(NOT TARGET sl_studio_core)
  return()
endif()

sl_add_test(NAME test_studio_logic SOURCES test_studio_logic.cpp LIBS sl_studio_core LABELS app)
sl_add_test(NAME test_studio_canvas SOURCES test_studio_canvas.cpp LIBS sl_studio_core LABELS app)
# The canvas against the figures, rendered headless from the viz fixture.
sl_add_test(NAME test_canvas_figure SOURCES test_canvas_figure.cpp
            LIBS sl_studio_core sl_viz_headless sl_viz_test_fixture LABELS app)
target_include_directories(test_canvas_figure PRIVATE ${PROJECT_SOURCE_DIR}/tests/viz)

# The tests' data: a simulated dataroot, its QA file and synthetic traces (see the source).
add_executable(studio_fixture studio_fixture.cpp)
target_link_libraries(studio_fixture PRIVATE sl_model sl_cli_args)
target_compile_definitions(studio_fixture PRIVATE SL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sl_warnings(studio_fixture)

# The backend client against `spatiallidar serve` and the hostile backends in backends/.
sl_add_test(NAME test_backend_client SOURCES test_backend_client.cpp LIBS sl_studio_core LABELS app)
target_compile_definitions(test_backend_client PRIVATE SL_CLI_BIN="$<TARGET_FILE:spatiallidar>"
                           SL_FIXTURE_BIN="$<TARGET_FILE:studio_fixture>")
add_dependencies(test_backend_client spatiallidar studio_fixture)

# Scripted tests of the real program (Python 3 + ImageMagick; the GUI test also Xvfb + xdotool).
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND)
  add_test(NAME studio_headless_screenshot
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_screenshot.py
                   --studio $<TARGET_FILE:spatiallidar-studio> --fixture $<TARGET_FILE:studio_fixture>
                   --golden ${CMAKE_CURRENT_SOURCE_DIR}/data/golden_triage.png --out ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(studio_headless_screenshot PROPERTIES LABELS "gui" TIMEOUT 300)
  add_test(NAME studio_gui_xdotool
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_gui.py
                   --studio $<TARGET_FILE:spatiallidar-studio> --fixture $<TARGET_FILE:studio_fixture>
                   --keep ${CMAKE_CURRENT_BINARY_DIR}/gui_test)
  # Each Xvfb test picks the first free display number: two started at once would pick the same
  # one, so they never run at the same time.
  set_tests_properties(studio_gui_xdotool PROPERTIES LABELS "gui" TIMEOUT 600 RESOURCE_LOCK xvfb_display)
  # A journal held by another process, or one that cannot be opened: the QA file opens read-only.
  add_test(NAME studio_readonly_labels
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_readonly_labels.py
                   --studio $<TARGET_FILE:spatiallidar-studio> --fixture $<TARGET_FILE:studio_fixture>)
  set_tests_properties(studio_readonly_labels PROPERTIES LABELS "gui" TIMEOUT 300)
  # The real checkpoint run live in the studio; skipped (exit 77) in a build without libtorch.
  add_test(NAME studio_live_checkpoint
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_live.py
                   --studio $<TARGET_FILE:spatiallidar-studio> --fixture $<TARGET_FILE:studio_fixture>
                   --checkpoint ${PROJECT_SOURCE_DIR}/assets/model/spatiallidar_lm.ckpt --out ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(studio_live_checkpoint PROPERTIES LABELS "gui" SKIP_RETURN_CODE 77 TIMEOUT 300)
  # --backend "spatiallidar serve ..." draws what --checkpoint draws; skipped (77) without libtorch.
  add_test(NAME studio_backend_screenshot
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_backend_screenshot.py
                   --studio $<TARGET_FILE:spatiallidar-studio> --cli $<TARGET_FILE:spatiallidar>
                   --fixture $<TARGET_FILE:studio_fixture>
                   --checkpoint ${PROJECT_SOURCE_DIR}/assets/model/spatiallidar_lm.ckpt --out ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(studio_backend_screenshot PROPERTIES LABELS "gui" SKIP_RETURN_CODE 77 TIMEOUT 600)
  # The window with a crashing, a hanging and a garbage-writing backend (skipped, 77, without
  # Xvfb or xdotool): it stays responsive, names the failure, restarts the backend, quits.
  add_test(NAME studio_gui_backend_hostile
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_backend_gui.py
                   --studio $<TARGET_FILE:spatiallidar-studio> --fixture $<TARGET_FILE:studio_fixture>
                   --keep ${CMAKE_CURRENT_BINARY_DIR}/backend_gui_test)
  set_tests_properties(studio_gui_backend_hostile PROPERTIES LABELS "gui" SKIP_RETURN_CODE 77 TIMEOUT 600
                       RESOURCE_LOCK xvfb_display)
endif()
