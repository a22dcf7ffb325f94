# Tests of the FIS reader and writer: Octave fuzzy-logic-toolkit's examples (copied into
# octave/, GPL-3, headers kept) replayed on evalfis reference tables (reference/, made by
# scripts/octave-fis-reference.m), fuzzylite's FIS twins of its examples, round trips and
# malformed files.
add_executable(fuzzy_fis_tests test_fis_reader.cpp test_fis_fuzzylite_dialect.cpp)
target_link_libraries(fuzzy_fis_tests PRIVATE fuzzy::fuzzy fuzzy_test_main)
target_compile_definitions(fuzzy_fis_tests PRIVATE FUZZY_FIS_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
find_path(FUZZY_FIS_FLL_EXAMPLES_DIR hybrid/tipper.fld
          PATHS /usr/share/doc/fuzzylite/examples /usr/local/share/doc/fuzzylite/examples
          DOC "fuzzylite's examples folder with .fis engines and .fld results (optional)")
if(FUZZY_FIS_FLL_EXAMPLES_DIR)
  target_compile_definitions(fuzzy_fis_tests PRIVATE FUZZY_FLL_EXAMPLES_DIR="${FUZZY_FIS_FLL_EXAMPLES_DIR}")
endif()
fuzzy_set_warnings(fuzzy_fis_tests)
catch_discover_tests(fuzzy_fis_tests)

# The `fuzzy` tool on FIS files (run as a subprocess, as in tests/cli).
if(TARGET fuzzy_cli)
  set(FUZZY_FIS_TEST_TMP_DIR "${CMAKE_CURRENT_BINARY_DIR}/tmp")
  file(MAKE_DIRECTORY "${FUZZY_FIS_TEST_TMP_DIR}")
  add_executable(fuzzy_fis_cli_tests test_fis_cli.cpp)
  target_link_libraries(fuzzy_fis_cli_tests PRIVATE fuzzy::fuzzy fuzzy_test_main)
  target_compile_definitions(fuzzy_fis_cli_tests PRIVATE
    FUZZY_CLI_PATH="$<TARGET_FILE:fuzzy_cli>"
    FUZZY_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}"
    FUZZY_FIS_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    FUZZY_TEST_TMP_DIR="${FUZZY_FIS_TEST_TMP_DIR}")
  if(FUZZY_FIS_FLL_EXAMPLES_DIR)
    target_compile_definitions(fuzzy_fis_cli_tests PRIVATE FUZZY_FLL_EXAMPLES_DIR="${FUZZY_FIS_FLL_EXAMPLES_DIR}")
  endif()
  # fuzzylite's own tool as the oracle of the writer's fuzzylite dialect (tests/cli finds it).
  find_program(FUZZY_FUZZYLITE_EXECUTABLE NAMES fuzzylite DOC "fuzzylite 6 command-line tool (test oracle)")
  if(FUZZY_FUZZYLITE_EXECUTABLE)
    target_compile_definitions(fuzzy_fis_cli_tests PRIVATE FUZZY_FUZZYLITE_PATH="${FUZZY_FUZZYLITE_EXECUTABLE}")
  endif()
  add_dependencies(fuzzy_fis_cli_tests fuzzy_cli)
  fuzzy_set_warnings(fuzzy_fis_cli_tests)
  catch_discover_tests(fuzzy_fis_cli_tests)
endif()
