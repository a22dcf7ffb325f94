# Replays docs/tutorial.md: every "$ command" line of its console blocks is run in a scratch
# copy of examples/tutorial/ and its output compared with the lines printed below it. The
# tutorial's C++ program is built here too (against the build tree, not an installed copy).
if(NOT TARGET fuzzy_cli)
  message(STATUS "fuzzy tests: FUZZY_BUILD_CLI is OFF, skipping the tutorial test")
  return()
endif()

add_executable(fuzzy_tutorial_evaluate "${PROJECT_SOURCE_DIR}/examples/tutorial/01_evaluate.cpp")
target_link_libraries(fuzzy_tutorial_evaluate PRIVATE fuzzy::fuzzy)
fuzzy_set_warnings(fuzzy_tutorial_evaluate)

set(FUZZY_TUTORIAL_TEST_TMP_DIR "${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY "${FUZZY_TUTORIAL_TEST_TMP_DIR}")
add_executable(fuzzy_tutorial_tests test_tutorial.cpp)
target_link_libraries(fuzzy_tutorial_tests PRIVATE fuzzy::fuzzy fuzzy_test_main)
target_include_directories(fuzzy_tutorial_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
target_compile_definitions(fuzzy_tutorial_tests PRIVATE
  FUZZY_CLI_PATH="$<TARGET_FILE:fuzzy_cli>"
  FUZZY_TUTORIAL_EVALUATE_PATH="$<TARGET_FILE:fuzzy_tutorial_evaluate>"
  FUZZY_TUTORIAL_MD="${PROJECT_SOURCE_DIR}/docs/tutorial.md"
  FUZZY_TUTORIAL_DIR="${PROJECT_SOURCE_DIR}/examples/tutorial"
  FUZZY_TEST_TMP_DIR="${FUZZY_TUTORIAL_TEST_TMP_DIR}")
add_dependencies(fuzzy_tutorial_tests fuzzy_cli fuzzy_tutorial_evaluate)
fuzzy_set_warnings(fuzzy_tutorial_tests)
catch_discover_tests(fuzzy_tutorial_tests)
