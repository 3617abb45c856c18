sl_add_test(NAME analysis_tests
  SOURCES query_metrics_test.cpp failure_taxonomy_test.cpp prl_ceiling_test.cpp error_histogram_test.cpp triage_table_test.cpp
          eval_report_test.cpp realism_test.cpp object_shares_test.cpp
  LIBS sl_model
  LABELS analysis)
