# Tests of the `fuzzy` tool (run as a subprocess), of the FLL writer, and the fuzzylite oracle.
# Each test writes its files under the build tree, never into the source tree.
set(FUZZY_CLI_TEST_TMP_DIR "${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY "${FUZZY_CLI_TEST_TMP_DIR}")

# The FLL writer needs only the library.
add_executable(fuzzy_fll_tests test_fll_writer.cpp)
target_link_libraries(fuzzy_fll_tests PRIVATE fuzzy::fuzzy fuzzy_test_main)
target_compile_definitions(fuzzy_fll_tests PRIVATE FUZZY_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}")
fuzzy_set_warnings(fuzzy_fll_tests)
catch_discover_tests(fuzzy_fll_tests)

if(TARGET fuzzy_cli)
  add_executable(fuzzy_cli_tests test_cli.cpp)
  target_link_libraries(fuzzy_cli_tests PRIVATE fuzzy::fuzzy fuzzy_test_main)
  target_compile_definitions(fuzzy_cli_tests PRIVATE
    FUZZY_CLI_PATH="$<TARGET_FILE:fuzzy_cli>"
    FUZZY_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}"
    FUZZY_TEST_TMP_DIR="${FUZZY_CLI_TEST_TMP_DIR}")
  # The tests run the tool, so building them must build it.
  add_dependencies(fuzzy_cli_tests fuzzy_cli)
  fuzzy_set_warnings(fuzzy_cli_tests)
  catch_discover_tests(fuzzy_cli_tests)
else()
  message(STATUS "fuzzy tests: FUZZY_BUILD_CLI is OFF, skipping the CLI tests")
endif()

# The oracle: fuzzylite's own command-line tool evaluates our FLL export.
find_program(FUZZY_FUZZYLITE_EXECUTABLE NAMES fuzzylite DOC "fuzzylite 6 command-line tool (test oracle)")
if(FUZZY_FUZZYLITE_EXECUTABLE)
  add_executable(fuzzy_oracle_tests test_fuzzylite_oracle.cpp)
  target_link_libraries(fuzzy_oracle_tests PRIVATE fuzzy::fuzzy fuzzy_test_main)
  target_compile_definitions(fuzzy_oracle_tests PRIVATE
    FUZZY_FUZZYLITE_PATH="${FUZZY_FUZZYLITE_EXECUTABLE}"
    FUZZY_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}"
    FUZZY_TEST_TMP_DIR="${FUZZY_CLI_TEST_TMP_DIR}")
  # Optional: fuzzylite's own example engines, to compare against on an FLL we did not write.
  find_path(FUZZY_FUZZYLITE_EXAMPLES_DIR hybrid/tipper.fll
            PATHS /usr/share/doc/fuzzylite/examples /usr/local/share/doc/fuzzylite/examples
            DOC "fuzzylite's examples folder (optional oracle input)")
  if(FUZZY_FUZZYLITE_EXAMPLES_DIR)
    target_compile_definitions(fuzzy_oracle_tests PRIVATE
      FUZZY_FUZZYLITE_EXAMPLES_DIR="${FUZZY_FUZZYLITE_EXAMPLES_DIR}"
      FUZZY_TESTS_CLI_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  else()
    message(STATUS "fuzzy tests: fuzzylite's examples were not found, skipping the tipper oracle test")
  endif()
  fuzzy_set_warnings(fuzzy_oracle_tests)
  catch_discover_tests(fuzzy_oracle_tests)
else()
  message(STATUS "fuzzy tests: the fuzzylite tool was not found, skipping the fuzzylite oracle test")
endif()

# libfuzzylite as an oracle for the term catalogue (linked into this test only, never the library).
find_path(FUZZY_FUZZYLITE_INCLUDE_DIR fl/Headers.h DOC "fuzzylite 6 headers (libfuzzylite-dev, test oracle)")
find_library(FUZZY_FUZZYLITE_LIBRARY NAMES fuzzylite DOC "fuzzylite 6 library (libfuzzylite-dev, test oracle)")
if(FUZZY_FUZZYLITE_INCLUDE_DIR AND FUZZY_FUZZYLITE_LIBRARY)
  add_executable(fuzzy_fuzzylite_terms_tests test_fuzzylite_terms.cpp)
  target_include_directories(fuzzy_fuzzylite_terms_tests SYSTEM PRIVATE "${FUZZY_FUZZYLITE_INCLUDE_DIR}")
  target_link_libraries(fuzzy_fuzzylite_terms_tests PRIVATE fuzzy::fuzzy fuzzy_test_main "${FUZZY_FUZZYLITE_LIBRARY}")
  fuzzy_set_warnings(fuzzy_fuzzylite_terms_tests)
  catch_discover_tests(fuzzy_fuzzylite_terms_tests)
else()
  message(STATUS "fuzzy tests: libfuzzylite was not found, skipping the term oracle test")
endif()
