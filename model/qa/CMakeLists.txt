# model/qa: the SpatialLiDAR-QA generator (docs/qa_rules.md) inside sl_model.
set(qa_sources
  geometry.cpp eligible.cpp pair_rule.cpp tasks.cpp rng.cpp sampling.cpp balance.cpp
  stats.cpp generator.cpp check.cpp)
list(TRANSFORM qa_sources PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
target_sources(sl_model PRIVATE ${qa_sources})
# Boundary cases (3 m, 20 m, the 3x rule) must fall as in check_qa.py: no fused multiply-add.
set_source_files_properties(${qa_sources} PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
