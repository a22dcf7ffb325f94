# Replays docs/tutorial.md: every "$ command" line of its console blocks is run in a scratch
# copy of examples/tutorial/ and its output compared with the lines printed below it. The
# tutorial's C++ program is built as the tutorial says, with find_package(fuzzy) against an
# installed copy of this build (the fixture below); the build-tree target is a fallback for
# running the test binary by hand.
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
  FUZZY_TUTORIAL_INSTALLED_EVALUATE_PATH="${CMAKE_CURRENT_BINARY_DIR}/installed/build/evaluate"
  FUZZY_TUTORIAL_CMAKELISTS="${PROJECT_SOURCE_DIR}/examples/tutorial/CMakeLists.txt"
  FUZZY_TUTORIAL_MD="${PROJECT_SOURCE_DIR}/docs/tutorial.md"
  FUZZY_TUTORIAL_DIR="${PROJECT_SOURCE_DIR}/examples/tutorial"
  FUZZY_TEST_TMP_DIR="${FUZZY_TUTORIAL_TEST_TMP_DIR}")
add_dependencies(fuzzy_tutorial_tests fuzzy_cli fuzzy_tutorial_evaluate)
fuzzy_set_warnings(fuzzy_tutorial_tests)

add_test(NAME fuzzy_tutorial_installed_build
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/installed
    -DTUTORIAL_DIR=${PROJECT_SOURCE_DIR}/examples/tutorial
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX=${CMAKE_CXX_COMPILER}
    "-DSANITIZE=${FUZZY_SANITIZE}"
    -P ${CMAKE_CURRENT_SOURCE_DIR}/build_installed_tutorial.cmake)
set_tests_properties(fuzzy_tutorial_installed_build PROPERTIES
  FIXTURES_SETUP fuzzy_tutorial_installed TIMEOUT 300 LABELS "packaging")
catch_discover_tests(fuzzy_tutorial_tests PROPERTIES FIXTURES_REQUIRED fuzzy_tutorial_installed)
