# app/studio/annotation: the studio's annotation store (labels, corrections, undo/redo, the
# durable journal, export). No GUI: the studio links it, and its tests build with SL_WITH_GUI=OFF.
add_library(sl_annotation STATIC
  checksums.cpp
  journal_file.cpp
  annotation_edit.cpp
  journal_entry.cpp
  annotation_store.cpp
  record_checker.cpp)
target_include_directories(sl_annotation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sl_annotation PUBLIC sl_model PRIVATE nlohmann_json::nlohmann_json)
sl_warnings(sl_annotation)
