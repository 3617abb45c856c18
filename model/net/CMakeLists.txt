# sl_net: SpatialLiDAR-LM on libtorch (CPU). Only the .cpp files include torch; the public
# headers the studio uses (inference.h, config.h, tokenizer.h) are torch-free.
find_package(Torch REQUIRED)

add_library(sl_net STATIC
  config.cpp tokenizer.cpp serialization.cpp voxel_grid.cpp
  patch_attention.cpp encoder.cpp lm.cpp prl.cpp spatial_lm.cpp
  examples.cpp checkpoint_format.cpp checkpoint.cpp losses.cpp train_util.cpp trainer.cpp pretrain.cpp
  inference.cpp evaluator.cpp)
target_include_directories(sl_net PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sl_net PUBLIC sl_model PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)
target_compile_definitions(sl_net PRIVATE SL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
sl_warnings(sl_net)
# torch/torch.h costs ~20 s per translation unit; one precompiled header serves them all.
target_precompile_headers(sl_net PRIVATE <torch/torch.h>)
# Loading the (large) precompiled header costs more than the torch-free files themselves.
set_source_files_properties(config.cpp checkpoint_format.cpp tokenizer.cpp serialization.cpp voxel_grid.cpp examples.cpp train_util.cpp
  evaluator.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
