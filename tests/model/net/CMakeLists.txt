# Network tests (label "net"). The tiny-training test is the slow one (~1-2 min on 2 cores).
find_package(Torch REQUIRED)
# Torch-free parts: the tokenizer and the checkpoint header / config checks.
sl_add_test(NAME test_net_tokenizer SOURCES test_tokenizer.cpp test_checkpoint_format.cpp
            LIBS sl_net nlohmann_json::nlohmann_json LABELS net)
sl_add_test(NAME test_net_unit SOURCES test_shapes.cpp test_prl.cpp test_offset.cpp test_checkpoint.cpp test_tensor_cache.cpp
            LIBS sl_net ${TORCH_LIBRARIES} LABELS net)
sl_add_test(NAME test_net_train SOURCES test_train_tiny.cpp test_train_resume.cpp test_train_hops.cpp test_pretrain.cpp LIBS sl_net ${TORCH_LIBRARIES} LABELS net)
if(SL_SANITIZE)  # fewer tiny-training steps under ASan (test_train_tiny.cpp)
  target_compile_definitions(test_net_train PRIVATE SL_SANITIZED_BUILD=1)
endif()
# Reuse sl_net's precompiled torch header (saves ~20 s per test source).
target_precompile_headers(test_net_unit REUSE_FROM sl_net)
target_precompile_headers(test_net_train REUSE_FROM sl_net)
sl_add_test(NAME test_net_augment SOURCES test_augment.cpp LIBS sl_net LABELS net)
