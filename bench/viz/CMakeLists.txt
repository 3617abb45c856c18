# In-process figure timings (Google Benchmark); the whole-process comparison with
# matplotlib is bench_render.py.
add_executable(bench_viz_render bench_viz_render.cpp)
target_link_libraries(bench_viz_render PRIVATE sl_viz_headless sl_viz_test_fixture benchmark::benchmark)
target_include_directories(bench_viz_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/viz)
sl_warnings(bench_viz_render)

# The OSMesa floor of a whole-process figure (bench_render.py prints render / floor): links
# libOSMesa and nothing else of the project.
pkg_check_modules(SL_OSMESA_FLOOR REQUIRED IMPORTED_TARGET osmesa)
add_executable(osmesa_floor osmesa_floor.cpp)
target_link_libraries(osmesa_floor PRIVATE PkgConfig::SL_OSMESA_FLOOR)
sl_warnings(osmesa_floor)
