# python/: the stdlib-only trace writer and the serve() side of the backend protocol.
add_test(NAME python_traces_writer
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_spatiallidar_traces.py $<TARGET_FILE:spatiallidar>)
set_tests_properties(python_traces_writer PROPERTIES LABELS "cli" TIMEOUT 60)
