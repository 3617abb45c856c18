# app/: the programs. cli/ = `spatiallidar`, studio/ = `spatiallidar-studio`.
add_subdirectory(cli)
# The annotation store (sl_annotation) needs no GUI: built and tested without the studio too.
add_subdirectory(studio/annotation)
if(SL_WITH_GUI)
  add_subdirectory(studio)
endif()
