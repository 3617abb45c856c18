# model/io: dataset loaders (nuScenes tables, KITTI object layout, PCD via PCL) -> sl_model.
# PCL (Debian libpcl-dev): only pcl_io + pcl_common are linked, and only by the run-time
# module libspatiallidar_pcd.so (pcd_pcl.cpp), so sl_model's programs do not map PCL and the
# VTK it pulls in until a .pcd is read. find_package(PCL) would hand over VTK's
# rendering/Qt targets too, and sl_model must not link any GL.
find_path(SL_PCL_INCLUDE_DIR pcl/io/pcd_io.h PATH_SUFFIXES pcl-1.13 pcl-1.12 pcl-1.11 pcl-1.10 REQUIRED)
find_library(SL_PCL_IO_LIBRARY pcl_io REQUIRED)
find_library(SL_PCL_COMMON_LIBRARY pcl_common REQUIRED)

# The official nuScenes splits are compiled in, so nothing reads assets/ at run time.
set(SL_SPLITS_FILE ${PROJECT_SOURCE_DIR}/assets/nuscenes_splits.json)
file(READ ${SL_SPLITS_FILE} SL_SPLITS_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${SL_SPLITS_FILE})
configure_file(nuscenes_splits_embed.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/nuscenes_splits_embed.cpp @ONLY)

set(sl_io_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/dataset.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scan_io.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/nuscenes_tables.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/nuscenes_loader.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/splits.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/kitti.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pcd.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/pcd_header.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/module_loader.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/nuscenes_splits_embed.cpp)
target_sources(sl_model PRIVATE ${sl_io_sources} dataset_cache.cpp)
# fuzz/ builds these alone (with model/classes.cpp), so a fuzz build needs no other part.
set_property(GLOBAL PROPERTY SL_IO_SOURCES ${sl_io_sources})

# Where module_loader.cpp looks for modules besides next to the program (module_loader.h).
file(RELATIVE_PATH sl_module_rel ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_PREFIX}/${SL_MODULE_INSTALL_DIR})
set_source_files_properties(module_loader.cpp TARGET_DIRECTORY sl_model PROPERTIES COMPILE_DEFINITIONS
  "SL_MODULE_BUILD_DIR=\"${SL_MODULE_BUILD_DIR}\";SL_BUILD_ROOT=\"${CMAKE_BINARY_DIR}\";SL_MODULE_REL_INSTALL_DIR=\"${sl_module_rel}\"")
target_link_libraries(sl_model PRIVATE ${CMAKE_DL_LIBS})

# PCL headers and libraries only in the module.
sl_add_module(sl_mod_pcd FILE libspatiallidar_pcd.so SOURCES pcd_pcl.cpp
              LIBS ${SL_PCL_IO_LIBRARY} ${SL_PCL_COMMON_LIBRARY})
target_include_directories(sl_mod_pcd PRIVATE ${PROJECT_SOURCE_DIR} ${SL_PCL_INCLUDE_DIR})
target_link_libraries(sl_mod_pcd PRIVATE Eigen3::Eigen)
# Programs that read scans through sl_model find the module built.
add_dependencies(sl_model sl_mod_pcd)
