sl_add_test(NAME test_model_core SOURCES test_classes.cpp test_qa_record.cpp test_trace.cpp test_trace_index.cpp test_record_index.cpp
            trace_samples.cpp test_output_file.cpp test_input_file.cpp
            LIBS sl_model LABELS core)
