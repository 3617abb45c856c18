# app/studio/annotation: the studio's annotation store (labels, corrections, undo/redo, the
# durable journal, export). No GUI: the studio links it, and its tests build with SL_WITH_GUI=OFF.
add_library(sl_annotation STATIC
  checksums.cpp
  journal_file.cpp
  annotation_edit.cpp
  journal_entry.cpp
  annotation_store.cpp)
target_include_directories(sl_annotation PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sl_annotation PUBLIC sl_model PRIVATE nlohmann_json::nlohmann_json)
# The docs/qa_rules.md re-check comes from model/qa once that part is in the tree.
if(EXISTS ${PROJECT_SOURCE_DIR}/model/qa/check.h AND EXISTS ${PROJECT_SOURCE_DIR}/model/qa/CMakeLists.txt)
  target_sources(sl_annotation PRIVATE record_checker.cpp)
  target_compile_definitions(sl_annotation PUBLIC SL_HAVE_QA_CHECK=1)
endif()
sl_warnings(sl_annotation)
