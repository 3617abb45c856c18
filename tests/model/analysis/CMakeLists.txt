sl_add_test(NAME test_analysis
  SOURCES test_query_metrics.cpp test_failure_taxonomy.cpp test_prl_ceiling.cpp test_error_histogram.cpp test_triage_table.cpp
          test_eval_report.cpp test_realism.cpp test_object_shares.cpp test_objectness.cpp
  LIBS sl_model
  LABELS analysis)
