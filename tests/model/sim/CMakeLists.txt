# Simulator tests (label "sim"): determinism, statistics, instances, loader round trip.
sl_add_test(NAME test_sim
  SOURCES test_sim_determinism.cpp test_sim_statistics.cpp test_sim_instances.cpp test_sim_roundtrip.cpp
          test_sim_elements.cpp
  LIBS sl_model nlohmann_json::nlohmann_json
  LABELS sim)
