# The `spatiallidar` program itself, run as a user would.
add_test(NAME cli_info COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_info.sh $<TARGET_FILE:spatiallidar>)
set_tests_properties(cli_info PROPERTIES LABELS "cli" TIMEOUT 120)
add_test(NAME cli_realism COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_realism.sh $<TARGET_FILE:spatiallidar>)
set_tests_properties(cli_realism PROPERTIES LABELS "cli" TIMEOUT 120)
# What the program loads: no libtorch / PCL / VTK for `render`, modules named when missing.
set(sl_have_net 0)
if(TARGET sl_mod_net)
  set(sl_have_net 1)
endif()
if(TARGET sl_mod_vtp)
  add_test(NAME cli_render_modules
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_render_modules.sh $<TARGET_FILE:spatiallidar> ${sl_have_net})
  set_tests_properties(cli_render_modules PROPERTIES LABELS "cli" TIMEOUT 300)
endif()
# Traces as a public format: check-traces, score == eval, the Python writer's example
# (python3-numpy), the JSON Schema (python3-jsonschema), malformed files.
add_test(NAME cli_traces
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_traces.sh $<TARGET_FILE:spatiallidar> ${sl_have_net})
set_tests_properties(cli_traces PROPERTIES LABELS "cli" TIMEOUT 300)
# Vector figures by the output's extension.
add_test(NAME cli_render_vector COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_render_vector.sh $<TARGET_FILE:spatiallidar>)
set_tests_properties(cli_render_vector PROPERTIES LABELS "cli" TIMEOUT 120)
# Sharding: eval --shard + merge-reports == unsharded eval, render --ids --shard, the Slurm
# example's local runner.
add_test(NAME cli_shard COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_shard.sh $<TARGET_FILE:spatiallidar> ${sl_have_net})
set_tests_properties(cli_shard PROPERTIES LABELS "cli" TIMEOUT 300)
# A failed eval names what was wrong (an empty split, records of another dataroot) and leaves
# no report or traces behind.
add_test(NAME cli_eval_errors COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_eval_errors.sh $<TARGET_FILE:spatiallidar> ${sl_have_net})
set_tests_properties(cli_eval_errors PROPERTIES LABELS "cli" TIMEOUT 300)
# Progress (count, rate, ETA) on a terminal only: sim, qa, batch render, eval, train.
add_test(NAME cli_progress COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_progress.sh $<TARGET_FILE:spatiallidar> ${sl_have_net})
set_tests_properties(cli_progress PROPERTIES LABELS "cli" TIMEOUT 300)
# The parser and the option definitions every command and the studio share.
sl_add_test(NAME test_cli_args SOURCES test_cli_args.cpp LIBS sl_cli_args LABELS cli)
# Every command's --help and the messages of a refused flag value, run as a user would.
set(sl_studio_bin "")
if(TARGET spatiallidar-studio)
  set(sl_studio_bin $<TARGET_FILE:spatiallidar-studio>)
endif()
add_test(NAME cli_usage
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_usage.sh $<TARGET_FILE:spatiallidar> ${sl_have_net} ${sl_studio_bin})
set_tests_properties(cli_usage PROPERTIES LABELS "cli" TIMEOUT 120)
