# The marine layer: ship model, MVFF track keeping and collision avoidance, simulator, and
# the mvff tool. Depends on fuzzy; nothing in fuzzy depends on it.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)

file(GLOB MARINE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
file(GLOB MARINE_PUBLIC_HEADERS CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/include/marine/*.hpp")

set(MARINE_INSTALL_SCENARIO_DIR "${CMAKE_INSTALL_DATADIR}/marine/scenarios")

add_library(marine ${MARINE_SOURCES} ${MARINE_PUBLIC_HEADERS})
# Consumers link fuzzy::marine, the same namespace as the rest of the package.
add_library(fuzzy::marine ALIAS marine)
target_compile_features(marine PUBLIC cxx_std_20)
target_include_directories(marine
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
         $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# Eigen appears in the public headers; nlohmann-json only in src/.
target_link_libraries(marine PUBLIC fuzzy::fuzzy Eigen3::Eigen
                             PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)
target_compile_definitions(marine PRIVATE
  MARINE_INSTALL_RULES_DIR="${CMAKE_INSTALL_FULL_DATADIR}/fuzzy/rules"
  MARINE_SOURCE_RULES_DIR="${FUZZY_SOURCE_RULES_DIR}"
  MARINE_INSTALL_SCENARIO_DIR="${CMAKE_INSTALL_PREFIX}/${MARINE_INSTALL_SCENARIO_DIR}"
  MARINE_SOURCE_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
set_target_properties(marine PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
                      POSITION_INDEPENDENT_CODE ON EXPORT_NAME marine)
fuzzy_set_warnings(marine)

find_package(CLI11 REQUIRED)
add_executable(mvff cli/mvff.cpp)
target_link_libraries(mvff PRIVATE fuzzy::marine CLI11::CLI11)
fuzzy_set_warnings(mvff)

install(TARGETS marine EXPORT marineTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS mvff
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/marine DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY scenarios/ DESTINATION ${MARINE_INSTALL_SCENARIO_DIR} FILES_MATCHING PATTERN "*.json")

# find_package(marine) gives fuzzy::marine (and pulls in fuzzy and Eigen3).
include(CMakePackageConfigHelpers)
set(MARINE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/marine)
install(EXPORT marineTargets NAMESPACE fuzzy:: DESTINATION ${MARINE_CMAKE_DIR})
configure_package_config_file(cmake/marineConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/marineConfig.cmake INSTALL_DESTINATION ${MARINE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/marineConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/marineConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/marineConfigVersion.cmake
        DESTINATION ${MARINE_CMAKE_DIR})
