find_package(Catch2 2 REQUIRED)
include(Catch)

add_library(fuzzy_test_main STATIC test_main.cpp)
target_link_libraries(fuzzy_test_main PUBLIC Catch2::Catch2)

file(GLOB FUZZY_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp")
add_executable(fuzzy_tests ${FUZZY_TEST_SOURCES})
target_link_libraries(fuzzy_tests PRIVATE fuzzy::fuzzy fuzzy_test_main)
# Only for test_eigen_batch.cpp (the optional fuzzy/eigen.hpp adapter); the library has no
# Eigen dependency.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
target_link_libraries(fuzzy_tests PRIVATE Eigen3::Eigen)
target_compile_definitions(fuzzy_tests PRIVATE
  FUZZY_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}"
  FUZZY_TESTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# test_batch_simd.cpp forces each of Highway's instruction sets in turn (its test hook).
find_package(hwy REQUIRED)
target_link_libraries(fuzzy_tests PRIVATE hwy::hwy)
fuzzy_set_warnings(fuzzy_tests)
catch_discover_tests(fuzzy_tests)
# The hostile FLD files are fed to the real tool.
if(TARGET fuzzy_cli)
  target_compile_definitions(fuzzy_tests PRIVATE FUZZY_CLI_PATH="$<TARGET_FILE:fuzzy_cli>")
  add_dependencies(fuzzy_tests fuzzy_cli)
endif()
if(FUZZY_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

# Further test groups own a folder each.
foreach(group IN ITEMS cli marine consumer schema fll fcl fis plot tutorial examples studio python semantics)
  if(group STREQUAL "marine" AND NOT TARGET fuzzy::marine)
    continue()  # FUZZY_BUILD_MARINE is OFF
  endif()
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${group}/CMakeLists.txt")
    add_subdirectory(${group})
  endif()
endforeach()
