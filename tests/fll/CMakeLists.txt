# Tests of the FLL reader: fuzzylite's example engines replayed on their .fld tables, round
# trips through to_fll / to_json, and malformed files.
add_executable(fuzzy_fll_reader_tests test_fll_reader.cpp)
target_link_libraries(fuzzy_fll_reader_tests PRIVATE fuzzy::fuzzy fuzzy_test_main)
target_compile_definitions(fuzzy_fll_reader_tests PRIVATE FUZZY_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}")
find_path(FUZZY_FLL_EXAMPLES_DIR hybrid/tipper.fld
          PATHS /usr/share/doc/fuzzylite/examples /usr/local/share/doc/fuzzylite/examples
          DOC "fuzzylite's examples folder with .fll engines and .fld results (optional)")
if(FUZZY_FLL_EXAMPLES_DIR)
  target_compile_definitions(fuzzy_fll_reader_tests PRIVATE FUZZY_FLL_EXAMPLES_DIR="${FUZZY_FLL_EXAMPLES_DIR}")
else()
  message(STATUS "fuzzy tests: fuzzylite's examples were not found, skipping the .fld replay")
endif()
fuzzy_set_warnings(fuzzy_fll_reader_tests)
catch_discover_tests(fuzzy_fll_reader_tests)

# The `fuzzy` tool on FLL files (run as a subprocess, as in tests/cli).
if(TARGET fuzzy_cli)
  set(FUZZY_FLL_TEST_TMP_DIR "${CMAKE_CURRENT_BINARY_DIR}/tmp")
  file(MAKE_DIRECTORY "${FUZZY_FLL_TEST_TMP_DIR}")
  add_executable(fuzzy_fll_cli_tests test_fll_cli.cpp)
  target_link_libraries(fuzzy_fll_cli_tests PRIVATE fuzzy::fuzzy fuzzy_test_main)
  target_compile_definitions(fuzzy_fll_cli_tests PRIVATE
    FUZZY_CLI_PATH="$<TARGET_FILE:fuzzy_cli>"
    FUZZY_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}"
    FUZZY_TEST_TMP_DIR="${FUZZY_FLL_TEST_TMP_DIR}")
  add_dependencies(fuzzy_fll_cli_tests fuzzy_cli)
  fuzzy_set_warnings(fuzzy_fll_cli_tests)
  catch_discover_tests(fuzzy_fll_cli_tests)
endif()

# fuzzylite 6 itself as the oracle for activation methods, chaining, lock-previous and engine
# types: the same FLL text is loaded by both libraries and evaluated on the same inputs.
find_library(FUZZY_FUZZYLITE_LIBRARY NAMES fuzzylite DOC "fuzzylite 6 library (test oracle)")
find_path(FUZZY_FUZZYLITE_INCLUDE_DIR fl/Headers.h DOC "fuzzylite 6 headers (test oracle)")
if(FUZZY_FUZZYLITE_LIBRARY AND FUZZY_FUZZYLITE_INCLUDE_DIR)
  add_executable(fuzzy_engine_oracle_tests test_engine_features.cpp)
  target_link_libraries(fuzzy_engine_oracle_tests PRIVATE fuzzy::fuzzy fuzzy_test_main ${FUZZY_FUZZYLITE_LIBRARY})
  # fuzzylite's headers are not ours to keep warning-free.
  target_include_directories(fuzzy_engine_oracle_tests SYSTEM PRIVATE ${FUZZY_FUZZYLITE_INCLUDE_DIR})
  if(FUZZY_FLL_EXAMPLES_DIR)
    target_compile_definitions(fuzzy_engine_oracle_tests PRIVATE FUZZY_FLL_EXAMPLES_DIR="${FUZZY_FLL_EXAMPLES_DIR}")
  endif()
  fuzzy_set_warnings(fuzzy_engine_oracle_tests)
  catch_discover_tests(fuzzy_engine_oracle_tests)
else()
  message(STATUS "fuzzy tests: libfuzzylite was not found, skipping the engine-feature oracle test")
endif()
