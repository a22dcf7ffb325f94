# libFuzzer targets (docs/reliability.md). Developer-only: built when FUZZY_BUILD_FUZZERS is ON,
# which needs clang. Use a dedicated build folder: the option instruments the fuzzy (and marine)
# libraries themselves with coverage and ASan/UBSan, so everything in that tree links the
# sanitizer runtimes. scripts/fuzz.sh configures, builds and runs them.
option(FUZZY_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(NOT FUZZY_BUILD_FUZZERS)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "FUZZY_BUILD_FUZZERS needs clang (libFuzzer), but the compiler is "
                  "${CMAKE_CXX_COMPILER_ID}; configure with -DCMAKE_CXX_COMPILER=clang++. "
                  "Skipping the fuzzers.")
  return()
endif()

# The libraries get coverage instrumentation without libFuzzer's main(); the sanitizers are
# linked into whatever uses them, so tests built in the same tree still link.
set(FUZZY_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined
                          -fno-omit-frame-pointer)
foreach(library IN ITEMS fuzzy marine)
  if(TARGET ${library})
    target_compile_options(${library} PRIVATE -fsanitize=fuzzer-no-link ${FUZZY_FUZZ_SANITIZERS})
    target_link_options(${library} INTERFACE -fsanitize=address,undefined)
  endif()
endforeach()

# One target per tests/fuzz/fuzz_<name>.cpp: a reader added later (FIS, FCL, ...) needs only its
# file, a seed folder tests/fuzz/corpus/fuzz_<name>/ and optionally fuzz_<name>.dict;
# scripts/fuzz.sh finds it the same way and shares the time budget among all of them.
file(GLOB FUZZY_FUZZ_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp")
set(FUZZY_FUZZ_TARGETS)
foreach(source IN LISTS FUZZY_FUZZ_SOURCES)
  get_filename_component(name "${source}" NAME_WE)
  if(name STREQUAL "fuzz_scenario_loader" AND NOT TARGET fuzzy::marine)
    continue()
  endif()
  list(APPEND FUZZY_FUZZ_TARGETS ${name})
endforeach()
foreach(name IN LISTS FUZZY_FUZZ_TARGETS)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE fuzzy::fuzzy)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${FUZZY_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  fuzzy_set_warnings(${name})
endforeach()
if(TARGET fuzz_scenario_loader)
  target_link_libraries(fuzz_scenario_loader PRIVATE fuzzy::marine)
endif()
target_compile_definitions(fuzz_evaluate PRIVATE FUZZY_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}")
