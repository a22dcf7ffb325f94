# Benchmarks: our engine against fuzzylite on the same rule bases (docs/benchmarks.md).
# fuzzylite is linked into the benchmark executable only, never into the library.
find_package(benchmark REQUIRED)

# fuzzylite installs a targets file but no config file, so find_package(fuzzylite) fails;
# use its pkg-config file, or look for the header and library directly.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FUZZYLITE QUIET IMPORTED_TARGET fuzzylite)
endif()
set(FUZZY_BENCH_FUZZYLITE_TARGET "")
if(FUZZYLITE_FOUND)
  set(FUZZY_BENCH_FUZZYLITE_TARGET PkgConfig::FUZZYLITE)
else()
  find_path(FUZZYLITE_INCLUDE_DIR fl/Headers.h)
  find_library(FUZZYLITE_LIBRARY NAMES fuzzylite)
  if(FUZZYLITE_INCLUDE_DIR AND FUZZYLITE_LIBRARY)
    add_library(fuzzy_bench_fuzzylite INTERFACE IMPORTED)
    target_include_directories(fuzzy_bench_fuzzylite SYSTEM INTERFACE ${FUZZYLITE_INCLUDE_DIR})
    target_link_libraries(fuzzy_bench_fuzzylite INTERFACE ${FUZZYLITE_LIBRARY})
    set(FUZZY_BENCH_FUZZYLITE_TARGET fuzzy_bench_fuzzylite)
  endif()
endif()

add_executable(bench_engines bench_engines.cpp)
target_link_libraries(bench_engines PRIVATE fuzzy::fuzzy benchmark::benchmark)
# The rule files are read from the source tree; FUZZY_RULES_DIR overrides this at run time.
target_compile_definitions(bench_engines PRIVATE
                           FUZZY_BENCH_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}")
fuzzy_set_warnings(bench_engines)

if(FUZZY_BENCH_FUZZYLITE_TARGET)
  message(STATUS "bench: comparing against fuzzylite")
  target_link_libraries(bench_engines PRIVATE ${FUZZY_BENCH_FUZZYLITE_TARGET})
  target_compile_definitions(bench_engines PRIVATE FUZZY_BENCH_WITH_FUZZYLITE=1)
else()
  message(STATUS "bench: fuzzylite not found (no pkg-config file, header or library); "
                 "building the benchmarks of our engine only")
endif()

# Issue 16: exact smooth centroids against fuzzylite's sampling.
if(FUZZY_BENCH_FUZZYLITE_TARGET)
  add_executable(bench_exact bench_exact.cpp)
  target_link_libraries(bench_exact PRIVATE fuzzy::fuzzy benchmark::benchmark ${FUZZY_BENCH_FUZZYLITE_TARGET})
  target_compile_definitions(bench_exact PRIVATE FUZZY_BENCH_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}"
                             FUZZY_BENCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  fuzzy_set_warnings(bench_exact)
endif()

# The SIMD batch beside the scalar row loop (issue 16): our engine only.
add_executable(bench_batch bench_batch.cpp)
target_link_libraries(bench_batch PRIVATE fuzzy::fuzzy benchmark::benchmark)
target_compile_definitions(bench_batch PRIVATE FUZZY_BENCH_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}")
fuzzy_set_warnings(bench_batch)

# mvff sweep throughput (issue 5, part 4): needs the marine layer.
if(TARGET fuzzy::marine)
  add_executable(bench_sweep bench_sweep.cpp)
  target_link_libraries(bench_sweep PRIVATE fuzzy::marine benchmark::benchmark)
  target_compile_definitions(bench_sweep PRIVATE FUZZY_BENCH_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}")
  fuzzy_set_warnings(bench_sweep)
endif()

# The C++ side of bench/bench_python.py (docs/benchmarks.md, "Python").
add_executable(bench_batch_file bench_batch_file.cpp)
target_link_libraries(bench_batch_file PRIVATE fuzzy::fuzzy)
fuzzy_set_warnings(bench_batch_file)
