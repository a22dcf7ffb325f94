# Runs as `cmake -P`, before the tutorial test: installs this build into a scratch prefix and
# builds examples/tutorial/ (its CMakeLists.txt does find_package(fuzzy)) against the
# installed files only, as the tutorial's last step tells a reader to. The tutorial test then
# runs that program for "$ build/evaluate heater.json 8".
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "command failed (${result}): ${ARGN}\n${out}\n${err}")
  endif()
endfunction()

# A sanitizer build (FUZZY_SANITIZE) installs an instrumented static library, which links only
# with the sanitizer runtimes: the reader's program then needs the same -fsanitize at link time.
# (The tutorial tests require this step as a fixture, so ctest runs it even in the sanitizer
# stages that exclude the "packaging" label.)
set(sanitize_flags)
if(SANITIZE)
  set(sanitize_flags "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=${SANITIZE}")
endif()
run(${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
run(${CMAKE_COMMAND} -S "${TUTORIAL_DIR}" -B "${WORK_DIR}/build" -G "${GENERATOR}"
    -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release
    ${sanitize_flags})
run(${CMAKE_COMMAND} --build "${WORK_DIR}/build")
if(NOT EXISTS "${WORK_DIR}/build/evaluate")
  message(FATAL_ERROR "the tutorial's project built no 'evaluate' program")
endif()
message("built ${WORK_DIR}/build/evaluate against ${prefix}")
