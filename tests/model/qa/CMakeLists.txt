sl_add_test(NAME test_qa_rules
  SOURCES test_geometry.cpp test_pair_rule.cpp test_tasks.cpp test_check.cpp
  LIBS sl_model LABELS qa)
sl_add_test(NAME test_qa_generator
  SOURCES test_generator.cpp
  LIBS sl_model LABELS qa)
sl_add_test(NAME test_qa_cli SOURCES test_qa_cli.cpp LIBS nlohmann_json::nlohmann_json LABELS qa)
target_compile_definitions(test_qa_cli PRIVATE SL_CLI_PATH="$<TARGET_FILE:spatiallidar>")
add_dependencies(test_qa_cli spatiallidar)
