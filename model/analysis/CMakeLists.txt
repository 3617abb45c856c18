# model/analysis: triage of answered queries (per-query error, failure taxonomy, histogram,
# filter + sort of the studio's table). Pure functions over QaRecord, Trace and Scene; no UI.
target_sources(sl_model PRIVATE
  label_status.cpp
  query_metrics.cpp
  failure_taxonomy.cpp
  prl_ceiling.cpp
  error_histogram.cpp
  triage_table.cpp
  eval_report.cpp
  report_merge.cpp
  trace_checks.cpp
  ground.cpp
  objectness.cpp
  realism.cpp
  object_shares.cpp)
