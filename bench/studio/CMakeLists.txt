# bench/studio: frame time of the studio under Xvfb with software GL (a script; run by hand or
# with `ninja bench_studio_frame_time`). Not a CTest test: timings are not pass/fail here.
if(TARGET spatiallidar-studio AND TARGET studio_fixture)
  add_custom_target(bench_studio_frame_time
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/frame_time.sh ${PROJECT_BINARY_DIR} 200
    DEPENDS spatiallidar-studio studio_fixture
    USES_TERMINAL)
endif()

# One sort or filter change of the triage table at val size (Google Benchmark; medians).
if(TARGET sl_studio_core)
  add_executable(bench_triage bench_triage.cpp)
  target_link_libraries(bench_triage PRIVATE sl_studio_core benchmark::benchmark)
  sl_warnings(bench_triage)
endif()
