file(GLOB MARINE_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
add_executable(marine_tests ${MARINE_TEST_SOURCES})
target_link_libraries(marine_tests PRIVATE fuzzy::marine fuzzy_test_main)
# The plot tests' small XML reader checks the SVG plots.
target_include_directories(marine_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../plot)
target_compile_definitions(marine_tests PRIVATE
  MARINE_TEST_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}"
  MARINE_TEST_SCENARIO_DIR="${PROJECT_SOURCE_DIR}/marine/scenarios"
  MARINE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MARINE_TEST_TMP_DIR="${CMAKE_CURRENT_BINARY_DIR}/tmp"
  MVFF_EXECUTABLE="$<TARGET_FILE:mvff>")
add_dependencies(marine_tests mvff)
fuzzy_set_warnings(marine_tests)
catch_discover_tests(marine_tests TEST_PREFIX "marine.")
