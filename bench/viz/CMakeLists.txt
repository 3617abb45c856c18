# In-process figure timings (Google Benchmark); the whole-process comparison with
# matplotlib is bench_render.py.
add_executable(bench_viz_render bench_viz_render.cpp)
target_link_libraries(bench_viz_render PRIVATE sl_viz_headless sl_viz_test_fixture benchmark::benchmark)
target_include_directories(bench_viz_render PRIVATE ${PROJECT_SOURCE_DIR}/tests/viz)
sl_warnings(bench_viz_render)
