# Tests of the FCL reader and writer: fuzzylite's FCL twins of its examples replayed on their
# .fld tables and against our reading of the FLL twins, round trips, and malformed files.
add_executable(fuzzy_fcl_tests test_fcl_reader.cpp test_fcl_cli.cpp)
target_link_libraries(fuzzy_fcl_tests PRIVATE fuzzy::fuzzy fuzzy_test_main)
find_path(FUZZY_FCL_EXAMPLES_DIR hybrid/tipper.fcl
          PATHS /usr/share/doc/fuzzylite/examples /usr/local/share/doc/fuzzylite/examples
          DOC "fuzzylite's examples folder with .fcl engines and .fld results (optional)")
if(FUZZY_FCL_EXAMPLES_DIR)
  target_compile_definitions(fuzzy_fcl_tests PRIVATE FUZZY_FCL_EXAMPLES_DIR="${FUZZY_FCL_EXAMPLES_DIR}")
else()
  message(STATUS "fuzzy tests: fuzzylite's examples were not found, skipping the FCL .fld replay")
endif()
if(TARGET fuzzy_cli)
  set(FUZZY_FCL_TEST_TMP_DIR "${CMAKE_CURRENT_BINARY_DIR}/tmp")
  file(MAKE_DIRECTORY "${FUZZY_FCL_TEST_TMP_DIR}")
  target_compile_definitions(fuzzy_fcl_tests PRIVATE
    FUZZY_CLI_PATH="$<TARGET_FILE:fuzzy_cli>"
    FUZZY_TEST_TMP_DIR="${FUZZY_FCL_TEST_TMP_DIR}")
  add_dependencies(fuzzy_fcl_tests fuzzy_cli)
endif()
fuzzy_set_warnings(fuzzy_fcl_tests)
catch_discover_tests(fuzzy_fcl_tests)
