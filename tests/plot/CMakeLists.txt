# Tests of the SVG plots (library) and of `fuzzy plot` / `fuzzy explain --svg` (tool).
# Each test writes its files under the build tree, never into the source tree.
set(FUZZY_PLOT_TEST_TMP_DIR "${CMAKE_CURRENT_BINARY_DIR}/tmp")
file(MAKE_DIRECTORY "${FUZZY_PLOT_TEST_TMP_DIR}")

# Optional: libxml2's checker as a second opinion on well-formedness, and librsvg to render.
find_program(FUZZY_XMLLINT_EXECUTABLE xmllint DOC "xmllint (libxml2-utils), optional for the plot tests")
find_program(FUZZY_RSVG_CONVERT_EXECUTABLE rsvg-convert DOC "rsvg-convert (librsvg2-bin), optional for the plot tests")

set(FUZZY_PLOT_TEST_SOURCES test_plot_svg.cpp)
if(TARGET fuzzy_cli)
  list(APPEND FUZZY_PLOT_TEST_SOURCES test_plot_cli.cpp)
endif()
add_executable(fuzzy_plot_tests ${FUZZY_PLOT_TEST_SOURCES})
target_link_libraries(fuzzy_plot_tests PRIVATE fuzzy::fuzzy fuzzy_test_main)
target_include_directories(fuzzy_plot_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/../cli)
target_compile_definitions(fuzzy_plot_tests PRIVATE
  FUZZY_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}"
  FUZZY_TEST_TMP_DIR="${FUZZY_PLOT_TEST_TMP_DIR}"
  FUZZY_XMLLINT="${FUZZY_XMLLINT_EXECUTABLE}"
  FUZZY_RSVG_CONVERT="${FUZZY_RSVG_CONVERT_EXECUTABLE}")
if(TARGET fuzzy_cli)
  target_compile_definitions(fuzzy_plot_tests PRIVATE FUZZY_CLI_PATH="$<TARGET_FILE:fuzzy_cli>")
  add_dependencies(fuzzy_plot_tests fuzzy_cli)
endif()
fuzzy_set_warnings(fuzzy_plot_tests)
catch_discover_tests(fuzzy_plot_tests)
