# The hostile-input matrix: test_hostile_inputs.py drives the real CLI with every class of bad
# input (outputs over inputs, extreme trace and flag values, damaged PCD files and
# checkpoints, duplicates, NaN points, parse errors) and checks exits, messages, time and
# memory bounds, and that no input file changed.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_FOUND AND TARGET spatiallidar AND SL_WITH_TORCH)
  add_test(NAME robustness_hostile_inputs
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/test_hostile_inputs.py --cli $<TARGET_FILE:spatiallidar>
                   --checkpoint ${PROJECT_SOURCE_DIR}/assets/model/spatiallidar_lm.ckpt)
  set_tests_properties(robustness_hostile_inputs PROPERTIES LABELS robustness TIMEOUT 900)
  if(SL_SANITIZE)  # ASan reserves terabytes of address space: RLIMIT_AS cannot bound it
    set_tests_properties(robustness_hostile_inputs PROPERTIES ENVIRONMENT SL_ROBUSTNESS_NO_MEMORY_LIMIT=1)
  endif()
endif()
