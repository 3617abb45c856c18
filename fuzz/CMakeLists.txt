# libFuzzer targets for the loaders' parsers (clang only; configure with -DSL_FUZZ=ON).
# scripts/fuzz.sh compiles with -fsanitize=fuzzer-no-link,address,undefined so the parsers are
# coverage-instrumented, and runs each target for a bounded time. The targets link only the
# loader sources (sl_io_fuzz), not all of sl_model.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SL_FUZZ=ON needs clang (libFuzzer): configure with CC=clang CXX=clang++")
endif()

get_property(sl_io_sources GLOBAL PROPERTY SL_IO_SOURCES)
add_library(sl_io_fuzz STATIC ${PROJECT_SOURCE_DIR}/model/classes.cpp ${PROJECT_SOURCE_DIR}/model/input_file.cpp
            ${sl_io_sources})
target_include_directories(sl_io_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sl_io_fuzz PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json
                      ${SL_PCL_IO_LIBRARY} ${SL_PCL_COMMON_LIBRARY})
set_source_files_properties(${PROJECT_SOURCE_DIR}/model/io/pcd.cpp TARGET_DIRECTORY sl_io_fuzz
                            PROPERTIES INCLUDE_DIRECTORIES "${SL_PCL_INCLUDE_DIR}")

foreach(target fuzz_scan_bin fuzz_nuscenes_table fuzz_kitti_text fuzz_pcd_boxes)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE sl_io_fuzz)
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  sl_warnings(${target})
endforeach()

# The trace reader (model/trace*.cpp): reading, the invariants of what it accepts, write + re-read.
add_library(sl_trace_fuzz STATIC ${PROJECT_SOURCE_DIR}/model/trace.cpp ${PROJECT_SOURCE_DIR}/model/trace_read.cpp
            ${PROJECT_SOURCE_DIR}/model/json_util.cpp ${PROJECT_SOURCE_DIR}/model/input_file.cpp
            ${PROJECT_SOURCE_DIR}/model/output_file.cpp)
target_include_directories(sl_trace_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sl_trace_fuzz PRIVATE nlohmann_json::nlohmann_json)
add_executable(fuzz_trace_reader fuzz_trace_reader.cpp)
target_link_libraries(fuzz_trace_reader PRIVATE sl_trace_fuzz)
target_compile_options(fuzz_trace_reader PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_trace_reader PRIVATE -fsanitize=fuzzer)
sl_warnings(fuzz_trace_reader)

# Both sides of the backend protocol (model/backend_protocol.cpp; inline points use the scan parser,
# reply traces the trace reader).
add_executable(fuzz_backend_protocol fuzz_backend_protocol.cpp ${PROJECT_SOURCE_DIR}/model/backend_protocol.cpp)
target_link_libraries(fuzz_backend_protocol PRIVATE sl_io_fuzz sl_trace_fuzz nlohmann_json::nlohmann_json)
target_compile_options(fuzz_backend_protocol PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_backend_protocol PRIVATE -fsanitize=fuzzer)
sl_warnings(fuzz_backend_protocol)

# Readers beyond the loaders, from their own sources (as sl_io_fuzz): QA records, checkpoint
# header + config (the torch-free part of sl_net), the tokenizer, annotation journal lines.
# Recipes link sl_viz, which they read names from.
set(m ${PROJECT_SOURCE_DIR}/model)
set(a ${PROJECT_SOURCE_DIR}/app/studio/annotation)
add_library(sl_readers_fuzz STATIC ${m}/classes.cpp ${m}/qa_record.cpp ${m}/json_util.cpp ${m}/input_file.cpp ${m}/output_file.cpp
            ${m}/net/checkpoint_format.cpp ${m}/net/config.cpp ${m}/net/tokenizer.cpp ${m}/net/examples.cpp
            ${m}/analysis/label_status.cpp ${a}/checksums.cpp ${a}/journal_file.cpp ${a}/journal_entry.cpp
            ${a}/annotation_edit.cpp)
target_include_directories(sl_readers_fuzz PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sl_readers_fuzz PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
foreach(target fuzz_qa_jsonl fuzz_checkpoint fuzz_tokenizer fuzz_journal_line fuzz_recipe)
  add_executable(${target} ${target}.cpp)
  if(target STREQUAL "fuzz_recipe")  # sl_viz brings sl_model, which holds the reader sources too
    target_link_libraries(${target} PRIVATE sl_viz)
  else()
    target_link_libraries(${target} PRIVATE sl_readers_fuzz)
  endif()
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  sl_warnings(${target})
endforeach()

# The figure builders and the GL renderer (OSMesa) fed fuzzed trace values and view options, on
# the viz tests' fixed scan.
add_executable(fuzz_figure fuzz_figure.cpp ${PROJECT_SOURCE_DIR}/tests/viz/synthetic.cpp)
target_include_directories(fuzz_figure PRIVATE ${PROJECT_SOURCE_DIR}/tests/viz)
target_link_libraries(fuzz_figure PRIVATE sl_viz_headless)
target_compile_options(fuzz_figure PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_figure PRIVATE -fsanitize=fuzzer)
sl_warnings(fuzz_figure)
