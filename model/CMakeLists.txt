# model/: the library with no UI, GL or window dependency.
#   sl_model  scene types, loaders (io/), simulator (sim/), QA generator (qa/), record I/O
#   sl_net    the SpatialLiDAR-LM network on libtorch (net/), training, evaluation, traces
add_library(sl_model STATIC classes.cpp qa_record.cpp trace.cpp trace_read.cpp trace_index.cpp record_index.cpp user_cache.cpp process_memory.cpp json_util.cpp input_file.cpp output_file.cpp progress.cpp
            backend_protocol.cpp)
target_include_directories(sl_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sl_model PUBLIC Eigen3::Eigen Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
sl_warnings(sl_model)

foreach(part io sim qa analysis)
  add_subdirectory(${part})
endforeach()
if(SL_WITH_TORCH)
  add_subdirectory(net)
endif()
