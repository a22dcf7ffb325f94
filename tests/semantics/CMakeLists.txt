# fuzzylite's semantics (issue 13): the ten differences as tests with fuzzylite's values, the long
# differential run's disagreements replayed against fuzzylite's stored outputs,
# fuzzylite's example engines against its tool, and the differential fuzzer.
set(FUZZY_SEMANTICS_TEST_TMP_DIR "${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY "${FUZZY_SEMANTICS_TEST_TMP_DIR}")
find_program(FUZZY_FUZZYLITE_EXECUTABLE NAMES fuzzylite DOC "fuzzylite 6 command-line tool (test oracle)")

add_executable(fuzzy_semantics_tests test_fuzzylite_causes.cpp test_fuzzylite_explain.cpp test_long_run_disagreements.cpp)
target_link_libraries(fuzzy_semantics_tests PRIVATE fuzzy::fuzzy fuzzy_test_main)
target_compile_definitions(fuzzy_semantics_tests PRIVATE FUZZY_TEST_TMP_DIR="${FUZZY_SEMANTICS_TEST_TMP_DIR}"
  FUZZY_LONG_RUN_DISAGREEMENTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/long_run_disagreements")
if(FUZZY_FUZZYLITE_EXECUTABLE)
  target_compile_definitions(fuzzy_semantics_tests PRIVATE FUZZY_FUZZYLITE_PATH="${FUZZY_FUZZYLITE_EXECUTABLE}")
else()
  message(STATUS "fuzzy tests: the fuzzylite tool was not found, the semantics tests use their hard-coded values only")
endif()
fuzzy_set_warnings(fuzzy_semantics_tests)
catch_discover_tests(fuzzy_semantics_tests)

# The differential fuzzer against the fuzzylite tool: its own CTest test, labelled
# "differential", 500 engines x 200 rows with a seed derived from the commit (printed with the
# command that replays it). Disagreements go, minimised, to differential/ in this build folder.
add_executable(fuzzy_fuzzylite_differential fuzzylite_differential.cpp)
target_link_libraries(fuzzy_fuzzylite_differential PRIVATE fuzzy::fuzzy)
target_compile_definitions(fuzzy_fuzzylite_differential PRIVATE FUZZY_TEST_TMP_DIR="${FUZZY_SEMANTICS_TEST_TMP_DIR}")
fuzzy_set_warnings(fuzzy_fuzzylite_differential)
if(FUZZY_FUZZYLITE_EXECUTABLE)
  execute_process(COMMAND git rev-parse --short=12 HEAD
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                  OUTPUT_VARIABLE FUZZY_DIFFERENTIAL_SEED OUTPUT_STRIP_TRAILING_WHITESPACE
                  ERROR_QUIET RESULT_VARIABLE FUZZY_GIT_RESULT)
  if(NOT FUZZY_GIT_RESULT EQUAL 0 OR FUZZY_DIFFERENTIAL_SEED STREQUAL "")
    set(FUZZY_DIFFERENTIAL_SEED "no-git")
  endif()
  # A fixed seed instead of the commit's, to rerun one CI run or hold one while a disagreement
  # is open (the second long run found none, docs/reliability.md; scripts/test.sh leaves it empty).
  set(FUZZY_DIFFERENTIAL_FIXED_SEED "" CACHE STRING "Seed of the fuzzylite differential test (empty: from the commit)")
  if(NOT FUZZY_DIFFERENTIAL_FIXED_SEED STREQUAL "")
    set(FUZZY_DIFFERENTIAL_SEED "${FUZZY_DIFFERENTIAL_FIXED_SEED}")
  endif()
  add_test(NAME fuzzylite_differential
           COMMAND fuzzy_fuzzylite_differential --seed ${FUZZY_DIFFERENTIAL_SEED} --engines 500 --rows 200
                   --fuzzylite "${FUZZY_FUZZYLITE_EXECUTABLE}" --out "${CMAKE_CURRENT_BINARY_DIR}/differential")
  set_tests_properties(fuzzylite_differential PROPERTIES LABELS "differential;oracle" TIMEOUT 600)
endif()

# fuzzylite's examples against its tool.
find_path(FUZZY_FUZZYLITE_EXAMPLES_DIR hybrid/tipper.fll
          PATHS /usr/share/doc/fuzzylite/examples /usr/local/share/doc/fuzzylite/examples
          DOC "fuzzylite's examples folder (optional oracle input)")
if(FUZZY_FUZZYLITE_EXECUTABLE AND FUZZY_FUZZYLITE_EXAMPLES_DIR)
  add_executable(fuzzy_fuzzylite_examples_tests test_fuzzylite_examples.cpp)
  target_link_libraries(fuzzy_fuzzylite_examples_tests PRIVATE fuzzy::fuzzy fuzzy_test_main)
  target_compile_definitions(fuzzy_fuzzylite_examples_tests PRIVATE
    FUZZY_TEST_TMP_DIR="${FUZZY_SEMANTICS_TEST_TMP_DIR}"
    FUZZY_FUZZYLITE_PATH="${FUZZY_FUZZYLITE_EXECUTABLE}"
    FUZZY_FUZZYLITE_EXAMPLES_DIR="${FUZZY_FUZZYLITE_EXAMPLES_DIR}")
  fuzzy_set_warnings(fuzzy_fuzzylite_examples_tests)
  catch_discover_tests(fuzzy_fuzzylite_examples_tests)
endif()
