# sl_net: SpatialLiDAR-LM on libtorch (CPU). Only the .cpp files include torch; the public
# headers the studio uses (inference.h, config.h, tokenizer.h) are torch-free.
find_package(Torch REQUIRED)

# build_info.cpp is regenerated on every build but rewritten only when the commit changes.
set(SL_BUILD_INFO ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(sl_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${SL_BUILD_INFO} -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${SL_BUILD_INFO}
  COMMENT "build_info.cpp: commit of the sources")

add_library(sl_net STATIC
  config.cpp tokenizer.cpp serialization.cpp voxel_grid.cpp
  patch_attention.cpp encoder.cpp lm.cpp prl.cpp spatial_lm.cpp
  examples.cpp checkpoint_format.cpp checkpoint.cpp losses.cpp train_util.cpp trainer.cpp pretrain.cpp
  inference.cpp evaluator.cpp augment.cpp tensor_cache.cpp ${SL_BUILD_INFO})
add_dependencies(sl_net sl_build_info)
target_include_directories(sl_net PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sl_net PUBLIC sl_model PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
target_compile_definitions(sl_net PRIVATE SL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sl_warnings(sl_net)
# torch/torch.h costs ~20 s per translation unit; one precompiled header serves them all.
target_precompile_headers(sl_net PRIVATE <torch/torch.h>)
# Loading the (large) precompiled header costs more than the torch-free files themselves.
set_source_files_properties(config.cpp checkpoint_format.cpp tokenizer.cpp serialization.cpp voxel_grid.cpp examples.cpp train_util.cpp
  evaluator.cpp augment.cpp tensor_cache.cpp ${SL_BUILD_INFO} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
