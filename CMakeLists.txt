cmake_minimum_required(VERSION 3.25)
project(fuzzy VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Fuzzy inference (Mamdani, Takagi-Sugeno) with JSON rule bases, and the MVFF marine navigator")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(FUZZY_BUILD_CLI "Build the fuzzy command-line tool" ON)
option(FUZZY_BUILD_MARINE "Build the marine (MVFF) layer and the mvff tool" ${PROJECT_IS_TOP_LEVEL})
option(FUZZY_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(FUZZY_BUILD_BENCHMARKS "Build the benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(FUZZY_BUILD_FUZZERS "Build the libFuzzer targets (clang only; use a separate build dir)" OFF)
# The PNG reference tests of the plots need rsvg-convert, python3 and the DejaVu fonts; missing
# any of them used to skip those tests silently, so by default it stops the configuration.
option(FUZZY_REQUIRE_RSVG "With the tests: fail to configure when the PNG reference tests cannot run (scripts/test.sh sets it)" OFF)
option(FUZZY_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
set(FUZZY_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined or thread")

include(GNUInstallDirs)

# Warnings for the project's own targets only; not part of any exported interface.
function(fuzzy_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic
                         $<$<BOOL:${FUZZY_WARNINGS_AS_ERRORS}>:-Werror>)
  # GCC 12 reports -Wrestrict inside libstdc++ for `"literal" + std::string` at -O2/-O3, a
  # known false positive (GCC bug 105329) in code that is fine; it is silenced for GCC 12 only.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
     AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    target_compile_options(${target} PRIVATE -Wno-restrict)
  endif()
endfunction()

if(FUZZY_SANITIZE)
  add_compile_options(-fsanitize=${FUZZY_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${FUZZY_SANITIZE})
endif()

# Where the rule files live in the source tree; tools fall back to it when run uninstalled.
set(FUZZY_SOURCE_RULES_DIR "${PROJECT_SOURCE_DIR}/rules")

add_subdirectory(fuzzy)

if(FUZZY_BUILD_MARINE AND EXISTS "${PROJECT_SOURCE_DIR}/marine/CMakeLists.txt")
  add_subdirectory(marine)
endif()

# Python bindings (fuzzyengine, docs/python.md): ON when pybind11 and NumPy are found in a
# top-level build without sanitizers (a sanitized extension cannot load into a plain python3).
set(FUZZY_PYTHON_DEFAULT OFF)
if(PROJECT_IS_TOP_LEVEL AND NOT FUZZY_SANITIZE)
  find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module NumPy)
  if(Python3_NumPy_FOUND)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_NumPy_FOUND AND pybind11_FOUND)
    set(FUZZY_PYTHON_DEFAULT ON)
  endif()
endif()
option(FUZZY_BUILD_PYTHON "Build the Python module fuzzyengine (pybind11, NumPy)" ${FUZZY_PYTHON_DEFAULT})
option(FUZZY_REQUIRE_PYTHON "Fail to configure when the Python module cannot be built (scripts/test.sh sets it)" OFF)
# Required means built: a build folder first configured where the module could not be built
# (scripts/paper.sh, with another python3 first on PATH) keeps FUZZY_BUILD_PYTHON=OFF in its
# cache, and scripts/test.sh must still build the module there once it can.
if(FUZZY_REQUIRE_PYTHON AND FUZZY_PYTHON_DEFAULT)
  set(FUZZY_BUILD_PYTHON ON CACHE BOOL "Build the Python module fuzzyengine (pybind11, NumPy)" FORCE)
endif()
if(FUZZY_REQUIRE_PYTHON AND NOT FUZZY_BUILD_PYTHON)
  message(FATAL_ERROR "FUZZY_REQUIRE_PYTHON: the Python module needs python3-dev, pybind11-dev and "
                      "python3-numpy (found: Python3 ${Python3_EXECUTABLE}, NumPy ${Python3_NumPy_FOUND}, "
                      "pybind11 ${pybind11_FOUND}), and a build without FUZZY_SANITIZE")
endif()
if(FUZZY_BUILD_PYTHON)
  add_subdirectory(fuzzy/python)
  if(TARGET fuzzy::marine)
    add_subdirectory(marine/python)
  endif()
endif()

install(DIRECTORY rules/ DESTINATION ${CMAKE_INSTALL_DATADIR}/fuzzy/rules FILES_MATCHING PATTERN "*.json")

if(FUZZY_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

if(FUZZY_BUILD_BENCHMARKS AND EXISTS "${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt")
  add_subdirectory(bench)
endif()
