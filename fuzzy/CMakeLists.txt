find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

file(GLOB_RECURSE FUZZY_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
file(GLOB_RECURSE FUZZY_PUBLIC_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/include/fuzzy/*.hpp")

add_library(fuzzy ${FUZZY_SOURCES} ${FUZZY_PUBLIC_HEADERS})
add_library(fuzzy::fuzzy ALIAS fuzzy)
target_compile_features(fuzzy PUBLIC cxx_std_20)
target_include_directories(fuzzy
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# nlohmann-json is an implementation detail (header-only, used in src/ only), so it is not part
# of the installed interface and consumers need not have it.
target_link_libraries(fuzzy PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json> Threads::Threads)
# Google Highway (Debian libhwy-dev): the SIMD batch, compiled for several instruction sets
# and chosen at run time (src/engine/batch_simd.cpp); no -march flag.
find_package(hwy REQUIRED)
target_link_libraries(fuzzy PRIVATE hwy::hwy)
# The vector code rounds as the scalar evaluate() does, operation for operation: GCC must not
# fuse its multiplies and adds (the AVX2 and AVX-512 targets have FMA, the scalar build not).
# The clipped-envelope centroid (src/defuzzifier/clip_envelope.cpp) is the same template in
# evaluate() and in the vector batch (src/engine/batch_simd_mamdani.cpp): same rule for both,
# also in a build whose flags enable FMA for the scalar code.
set_source_files_properties(src/engine/batch_simd.cpp src/engine/batch_simd_mamdani.cpp
                            src/defuzzifier/clip_envelope.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
set_target_properties(fuzzy PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                      POSITION_INDEPENDENT_CODE ON EXPORT_NAME fuzzy)
fuzzy_set_warnings(fuzzy)

if(FUZZY_BUILD_CLI)
  find_package(CLI11 REQUIRED)
  file(GLOB FUZZY_CLI_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
endif()
if(FUZZY_BUILD_CLI AND FUZZY_CLI_SOURCES)
  add_executable(fuzzy_cli ${FUZZY_CLI_SOURCES})
  set_target_properties(fuzzy_cli PROPERTIES OUTPUT_NAME fuzzy)
  target_link_libraries(fuzzy_cli PRIVATE fuzzy::fuzzy CLI11::CLI11)
  fuzzy_set_warnings(fuzzy_cli)
  include(cli/studio/studio.cmake)
  install(TARGETS fuzzy_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# --- installation: headers, library, CMake package, pkg-config ---
include(CMakePackageConfigHelpers)
set(FUZZY_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/fuzzy)

install(TARGETS fuzzy EXPORT fuzzyTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/fuzzy DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT fuzzyTargets NAMESPACE fuzzy:: DESTINATION ${FUZZY_CMAKE_DIR})
configure_package_config_file(cmake/fuzzyConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/fuzzyConfig.cmake INSTALL_DESTINATION ${FUZZY_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/fuzzyConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fuzzyConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/fuzzyConfigVersion.cmake
        DESTINATION ${FUZZY_CMAKE_DIR})

# A relocatable .pc: the prefix is found from the file's own location, so an install moved or
# made with `cmake --install --prefix` elsewhere still works.
file(RELATIVE_PATH FUZZY_PC_TO_PREFIX "/prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/prefix")
configure_file(cmake/fuzzy.pc.in ${CMAKE_CURRENT_BINARY_DIR}/fuzzy.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/fuzzy.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
