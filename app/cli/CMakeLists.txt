# `spatiallidar`: one executable, one cmd_<name>.cpp per subcommand. The subcommands that
# need libtorch live in the run-time module libspatiallidar_net.so (net_module.cpp) that
# the program loads only for them (net_commands.cpp forwards), so `render`, `sim`, `info`
# and `qa` start without mapping libtorch. PCD reading (PCL) and .vtp export (VTK) are
# modules of model/io and viz in the same way (cmake/helpers.cmake: sl_add_module).
# sl_cli_args: the option definitions (options.cpp) and the parser over CLI11 (args.cpp), shared
# with the studio; CLI11's headers are compiled into args.cpp only.
find_package(CLI11 REQUIRED CONFIG)
add_library(sl_cli_args STATIC args.cpp options.cpp dataset_args.cpp)
target_include_directories(sl_cli_args PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sl_cli_args PUBLIC sl_model PRIVATE CLI11::CLI11)
sl_warnings(sl_cli_args)

add_executable(spatiallidar main.cpp)
target_link_libraries(spatiallidar PRIVATE sl_cli_args sl_model)
# Only what a command uses at start-up is loaded: a shared library nothing references is not
# recorded as needed.
target_link_options(spatiallidar PRIVATE -Wl,--as-needed)
sl_warnings(spatiallidar)
install(TARGETS spatiallidar RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

set(SL_CLI_COMMANDS sim info qa render export_vtp check_traces score realism merge_reports)
# Subcommands that need the network: in the module when sl_net is built, else each says that
# the build leaves the network out (cmd_unavailable.cpp).
set(SL_NET_COMMANDS pretrain_encoder train eval ask serve)
foreach(cmd IN LISTS SL_CLI_COMMANDS)
  target_sources(spatiallidar PRIVATE cmd_${cmd}.cpp)
endforeach()
if(TARGET sl_net)
  set(net_sources net_module.cpp)
  foreach(cmd IN LISTS SL_NET_COMMANDS)
    list(APPEND net_sources cmd_${cmd}.cpp)
  endforeach()
  sl_add_module(sl_mod_net FILE libspatiallidar_net.so SOURCES ${net_sources} LIBS sl_net sl_cli_args)
  target_sources(spatiallidar PRIVATE net_commands.cpp)
  target_compile_definitions(spatiallidar PRIVATE SL_HAVE_NET=1)
  add_dependencies(spatiallidar sl_mod_net)
else()
  target_sources(spatiallidar PRIVATE cmd_unavailable.cpp)
endif()
target_link_libraries(spatiallidar PRIVATE sl_viz_headless)
