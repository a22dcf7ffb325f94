# Proves the library links into an unrelated project: install this build into a scratch
# prefix, then build and run a separate CMake project (find_package) and a pkg-config build
# against it.
add_test(NAME consumer_installed_package
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
    -DPROJECT_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
    -DRULE_FILE=${FUZZY_SOURCE_RULES_DIR}/track_keeping.json
    -DGENERATOR=${CMAKE_GENERATOR}
    -DCXX=${CMAKE_CXX_COMPILER}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer_test.cmake)
set_tests_properties(consumer_installed_package PROPERTIES
  PASS_REGULAR_EXPRESSION "cmake consumer: alpha=0\\.5000[0-9]* beta=0\\.5000.*pkg-config consumer: alpha=0\\.5000"
  TIMEOUT 300
  LABELS "packaging")
