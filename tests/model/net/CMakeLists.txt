# Network tests (label "net"). The tiny-training test is the slow one (~1-2 min on 2 cores).
find_package(Torch REQUIRED)
# Torch-free parts: the tokenizer and the checkpoint header / config checks.
sl_add_test(NAME net_tokenizer_tests SOURCES test_tokenizer.cpp test_checkpoint_format.cpp
            LIBS sl_net nlohmann_json::nlohmann_json LABELS net)
sl_add_test(NAME net_unit_tests SOURCES test_shapes.cpp test_prl.cpp test_offset.cpp test_checkpoint.cpp test_tensor_cache.cpp
            LIBS sl_net ${TORCH_LIBRARIES} LABELS net)
sl_add_test(NAME net_train_tests SOURCES test_train_tiny.cpp test_train_resume.cpp test_train_hops.cpp LIBS sl_net ${TORCH_LIBRARIES} LABELS net)
if(SL_SANITIZE)  # fewer tiny-training steps under ASan (test_train_tiny.cpp)
  target_compile_definitions(net_train_tests PRIVATE SL_SANITIZED_BUILD=1)
endif()
# Reuse sl_net's precompiled torch header (saves ~20 s per test source).
target_precompile_headers(net_unit_tests REUSE_FROM sl_net)
target_precompile_headers(net_train_tests REUSE_FROM sl_net)
sl_add_test(NAME net_augment_tests SOURCES test_augment.cpp LIBS sl_net LABELS net)
