# viz tests (label "viz"): figure data, layout, trace checks, PNG I/O, and golden images
# rendered headless through OSMesa (no display needed).
add_library(sl_viz_test_fixture STATIC synthetic.cpp)
target_link_libraries(sl_viz_test_fixture PUBLIC sl_model)
sl_warnings(sl_viz_test_fixture)

sl_add_test(NAME test_viz_figure SOURCES test_figure.cpp test_label_placement.cpp
            LIBS sl_viz sl_viz_headless sl_viz_test_fixture LABELS viz)
sl_add_test(NAME test_viz_golden SOURCES test_golden.cpp
            LIBS sl_viz_headless sl_viz_test_fixture LABELS viz)
sl_add_test(NAME test_viz_vector SOURCES test_vector.cpp
            LIBS sl_viz_headless sl_viz_test_fixture LABELS viz)

if(TARGET sl_viz_vtp)
  find_package(VTK COMPONENTS IOXML CommonCore CommonDataModel QUIET)
  sl_add_test(NAME test_viz_vtp SOURCES test_vtp.cpp
              LIBS sl_viz sl_viz_vtp sl_viz_test_fixture ${VTK_LIBRARIES} LABELS viz)
endif()

# Developer tool for screenshots before a trained model exists (not run by CTest).
add_executable(viz_make_trace make_trace_tool.cpp)
target_link_libraries(viz_make_trace PRIVATE sl_viz_test_fixture sl_model)
