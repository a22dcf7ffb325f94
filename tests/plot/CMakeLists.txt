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
  FUZZY_TESTS_DIR="${PROJECT_SOURCE_DIR}/tests"
  FUZZY_TEST_TMP_DIR="${FUZZY_PLOT_TEST_TMP_DIR}"
  FUZZY_XMLLINT="${FUZZY_XMLLINT_EXECUTABLE}"
  FUZZY_RSVG_CONVERT="${FUZZY_RSVG_CONVERT_EXECUTABLE}")
if(TARGET fuzzy_cli)
  target_compile_definitions(fuzzy_plot_tests PRIVATE FUZZY_CLI_PATH="$<TARGET_FILE:fuzzy_cli>")
  add_dependencies(fuzzy_plot_tests fuzzy_cli)
endif()
fuzzy_set_warnings(fuzzy_plot_tests)
catch_discover_tests(fuzzy_plot_tests)

# One term plot and one rule viewer, rasterised by librsvg and compared with committed PNGs
# (tests/plot/reference/README.md says how to regenerate them); a third run moves a term and
# must be caught. Needs rsvg-convert (Debian librsvg2-bin), python3 and the DejaVu fonts the
# references were drawn with (fonts-dejavu-core); FUZZY_REQUIRE_RSVG makes their absence an
# error rather than a skipped test.
find_package(Python3 COMPONENTS Interpreter)
find_file(FUZZY_DEJAVU_SANS_FONT DejaVuSans.ttf
  PATHS /usr/share/fonts /usr/local/share/fonts PATH_SUFFIXES truetype/dejavu dejavu TTF
  DOC "DejaVu Sans (fonts-dejavu-core), which the reference PNGs were drawn with")
set(missing)
if(NOT FUZZY_RSVG_CONVERT_EXECUTABLE)
  list(APPEND missing "rsvg-convert (Debian librsvg2-bin)")
endif()
if(NOT Python3_Interpreter_FOUND)
  list(APPEND missing "python3")
endif()
if(NOT FUZZY_DEJAVU_SANS_FONT)
  list(APPEND missing "DejaVuSans.ttf (Debian fonts-dejavu-core)")
endif()
if(TARGET fuzzy_cli AND NOT missing)
  foreach(case IN ITEMS term explain moved)
    add_test(NAME fuzzy_plot_png_${case}
      COMMAND ${CMAKE_COMMAND}
        -DCASE=${case}
        -DFUZZY_CLI=$<TARGET_FILE:fuzzy_cli>
        -DRSVG_CONVERT=${FUZZY_RSVG_CONVERT_EXECUTABLE}
        -DPYTHON=${Python3_EXECUTABLE}
        -DCOMPARE=${CMAKE_CURRENT_SOURCE_DIR}/png_compare.py
        -DRULES_DIR=${FUZZY_SOURCE_RULES_DIR}
        -DREFERENCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/reference
        -DWORK_DIR=${FUZZY_PLOT_TEST_TMP_DIR}/png
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_png_test.cmake)
    set_tests_properties(fuzzy_plot_png_${case} PROPERTIES LABELS "plot" TIMEOUT 300)
  endforeach()
elseif(TARGET fuzzy_cli)
  list(JOIN missing ", " missing_text)
  if(FUZZY_REQUIRE_RSVG)
    message(FATAL_ERROR "fuzzy tests: the PNG reference tests of the plots need ${missing_text}. "
                        "Install them (scripts/setup-debian.sh), or configure with "
                        "-DFUZZY_REQUIRE_RSVG=OFF to build the tests without them.")
  endif()
  message(WARNING "fuzzy tests: ${missing_text} missing and FUZZY_REQUIRE_RSVG is OFF: "
                  "the PNG reference tests of the plots are not run")
endif()
