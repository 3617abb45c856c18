# viz/: figures as data, one GL renderer, headless OSMesa output.
#   sl_gl_api        the run-time GL function table (viz/gl_api.h); links no GL provider
#   sl_imgui_core    Debian's libimgui.a without its imgui_impl_opengl3.o (that object loads
#                    GL through gl3w + libGL and fails under OSMesa; viz/README.md)
#   sl_imgui_gl      Debian's imgui_impl_opengl3.cpp compiled against viz/gl_api.h
#   sl_viz           builders, layout, fonts, renderer (needs a current context; creates none)
#   sl_viz_headless  OSMesa context + PNG (libspng); SVG and PDF export (cairo)
pkg_check_modules(SL_OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(SL_SPNG REQUIRED IMPORTED_TARGET spng)
pkg_check_modules(SL_STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(SL_CAIRO REQUIRED IMPORTED_TARGET cairo)

add_library(sl_gl_api STATIC gl_api.cpp)
target_include_directories(sl_gl_api PUBLIC ${PROJECT_SOURCE_DIR})
sl_warnings(sl_gl_api)

# Strip Debian's opengl3 backend object from a copy of libimgui.a, so whichever order a
# program lists its libraries in, ImGui_ImplOpenGL3_* can only come from sl_imgui_gl.
find_library(SL_IMGUI_ARCHIVE NAMES libimgui.a REQUIRED)
set(SL_IMGUI_CORE ${CMAKE_CURRENT_BINARY_DIR}/libimgui_core.a)
file(COPY_FILE ${SL_IMGUI_ARCHIVE} ${SL_IMGUI_CORE} ONLY_IF_DIFFERENT)
execute_process(COMMAND ${CMAKE_AR} t ${SL_IMGUI_CORE} OUTPUT_VARIABLE imgui_members)
if(imgui_members MATCHES "imgui_impl_opengl3\\.o")
  execute_process(COMMAND ${CMAKE_AR} d ${SL_IMGUI_CORE} imgui_impl_opengl3.o
                  RESULT_VARIABLE ar_rc)
  if(NOT ar_rc EQUAL 0)
    message(FATAL_ERROR "could not remove imgui_impl_opengl3.o from ${SL_IMGUI_CORE}")
  endif()
endif()
add_library(sl_imgui_core STATIC IMPORTED GLOBAL)
set_target_properties(sl_imgui_core PROPERTIES IMPORTED_LOCATION ${SL_IMGUI_CORE})
target_include_directories(sl_imgui_core INTERFACE /usr/include/imgui /usr/include/imgui/backends)
target_link_libraries(sl_imgui_core INTERFACE PkgConfig::SL_STB m)

set(SL_IMGUI_OPENGL3_SRC /usr/share/doc/libimgui-dev/examples/backends/imgui_impl_opengl3.cpp)
if(NOT EXISTS ${SL_IMGUI_OPENGL3_SRC})
  message(FATAL_ERROR "${SL_IMGUI_OPENGL3_SRC} not found: install libimgui-dev (scripts/setup.sh)")
endif()
add_library(sl_imgui_gl STATIC ${SL_IMGUI_OPENGL3_SRC})
target_compile_definitions(sl_imgui_gl PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM)
target_compile_options(sl_imgui_gl PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/gl_api.h)
target_link_libraries(sl_imgui_gl PUBLIC sl_imgui_core sl_gl_api)

add_library(sl_viz STATIC
  colormap.cpp
  fonts.cpp
  figure_layout.cpp
  label_placement.cpp
  figure_builders.cpp
  figure_builders_trace.cpp
  builder_parts.cpp
  bev_layers.cpp
  bev_layers_trace.cpp
  bev_canvas.cpp
  recipe.cpp
  gl_renderer.cpp
  draw_list.cpp
  figure_style.cpp
  realism_figure.cpp)
target_include_directories(sl_viz PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sl_viz PUBLIC sl_model sl_gl_api PRIVATE sl_imgui_core nlohmann_json::nlohmann_json)
sl_warnings(sl_viz)

add_library(sl_viz_headless STATIC headless_context.cpp headless_renderer.cpp png_io.cpp
  vector_export.cpp vector_canvas_svg.cpp vector_canvas_pdf.cpp)
target_link_libraries(sl_viz_headless PUBLIC sl_viz PRIVATE PkgConfig::SL_OSMESA PkgConfig::SL_SPNG PkgConfig::SL_CAIRO
  sl_imgui_core)
sl_warnings(sl_viz_headless)

# VTK export (`spatiallidar export-vtp`). VTK headers stay in vtp_export.cpp, and VTK is
# linked only by the run-time module libspatiallidar_vtp.so; sl_viz_vtp is the small
# forwarder programs link (vtp_loader.cpp), so they map VTK only when they export.
find_package(VTK COMPONENTS IOXML CommonCore CommonDataModel QUIET)
if(VTK_FOUND)
  sl_add_module(sl_mod_vtp FILE libspatiallidar_vtp.so
                SOURCES vtp_export.cpp vtp_module.cpp ${PROJECT_SOURCE_DIR}/model/output_file.cpp
                        ${PROJECT_SOURCE_DIR}/model/input_file.cpp LIBS ${VTK_LIBRARIES})
  target_include_directories(sl_mod_vtp PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(sl_mod_vtp PRIVATE Eigen3::Eigen)
  add_library(sl_viz_vtp STATIC vtp_loader.cpp)
  target_link_libraries(sl_viz_vtp PUBLIC sl_model)
  add_dependencies(sl_viz_vtp sl_mod_vtp)
  sl_warnings(sl_viz_vtp)
  target_link_libraries(sl_viz_headless PUBLIC sl_viz_vtp)
  target_compile_definitions(sl_viz_headless PUBLIC SL_HAVE_VTK=1)
else()
  message(STATUS "VTK (IOXML) not found: export-vtp is not built")
endif()
