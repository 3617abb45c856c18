# The annotation store: edits, undo/redo, journal replay and recovery, export, and a crash test
# that SIGKILLs a writer process (journal_writer) mid-stream.

add_executable(journal_writer journal_writer.cpp)
target_link_libraries(journal_writer PRIVATE sl_annotation)
sl_warnings(journal_writer)

sl_add_test(NAME test_annotation
  SOURCES test_checksums.cpp test_journal_file.cpp test_annotation_edit.cpp test_annotation_store.cpp
          test_journal_crash.cpp test_qa_recheck.cpp
  LIBS sl_annotation
  LABELS annotation)
add_dependencies(test_annotation journal_writer)
target_compile_definitions(test_annotation PRIVATE SL_JOURNAL_WRITER="$<TARGET_FILE:journal_writer>")
