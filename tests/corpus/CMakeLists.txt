# The hostile-input corpus (tests/data/bad/MANIFEST.tsv) through the CLI and the editor's open path.
add_executable(corpus_test corpus_test.cpp)
target_compile_features(corpus_test PRIVATE cxx_std_20)
add_dependencies(corpus_test zooworld-cli)
set(ZOO_CORPUS_ARGS --manifest ${PROJECT_SOURCE_DIR}/tests/data/bad/MANIFEST.tsv)
# Sanitizer builds are slower and use more memory by design: every check but the CPU and memory bounds.
if(ZOO_SANITIZE)
  list(APPEND ZOO_CORPUS_ARGS --relaxed)
endif()
add_test(NAME corpus.cli
  COMMAND corpus_test ${ZOO_CORPUS_ARGS} --cli $<TARGET_FILE:zooworld-cli> --work ${CMAKE_CURRENT_BINARY_DIR}/cli)
set_tests_properties(corpus.cli PROPERTIES LABELS "cli;corpus" TIMEOUT 1200)
if(TARGET zooworld)
  add_dependencies(corpus_test zooworld)
  add_test(NAME corpus.editor
    COMMAND corpus_test ${ZOO_CORPUS_ARGS} --cli $<TARGET_FILE:zooworld-cli> --editor $<TARGET_FILE:zooworld>
            --only-editor --work ${CMAKE_CURRENT_BINARY_DIR}/editor)
  set_tests_properties(corpus.editor PROPERTIES LABELS "ui;corpus" TIMEOUT 1200)
endif()
