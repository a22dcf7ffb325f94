# `fuzzy studio`, included by fuzzy/CMakeLists.txt into the fuzzy_cli target. It needs
# cpp-httplib (Debian: libcpp-httplib-dev); without it the subcommand says so and exits 2.
set(FUZZY_STUDIO_DIR "${CMAKE_CURRENT_SOURCE_DIR}/cli/studio")
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(FUZZY_HTTPLIB QUIET IMPORTED_TARGET cpp-httplib)
endif()
if(NOT FUZZY_HTTPLIB_FOUND)
  message(STATUS "fuzzy studio: cpp-httplib not found (apt-get install libcpp-httplib-dev); "
                 "`fuzzy studio` will only say it is missing")
  target_sources(fuzzy_cli PRIVATE "${FUZZY_STUDIO_DIR}/unavailable_command.cpp")
  set(FUZZY_STUDIO_BUILT OFF CACHE INTERNAL "fuzzy studio is part of the fuzzy tool")
  return()
endif()
set(FUZZY_STUDIO_BUILT ON CACHE INTERNAL "fuzzy studio is part of the fuzzy tool")

# The page's files are compiled into the tool: an installed `fuzzy` serves them with nothing
# to find at run time, and no other file can be served by mistake.
set(FUZZY_STUDIO_WEB_FILES index.html studio.css common.js edits.js viewer.js variables.js rules_surface.js studio.js)
list(TRANSFORM FUZZY_STUDIO_WEB_FILES PREPEND "${FUZZY_STUDIO_DIR}/web/" OUTPUT_VARIABLE FUZZY_STUDIO_WEB_PATHS)
list(JOIN FUZZY_STUDIO_WEB_FILES "|" FUZZY_STUDIO_WEB_NAMES)
set(FUZZY_STUDIO_ASSETS_CPP "${CMAKE_CURRENT_BINARY_DIR}/studio_assets.cpp")
add_custom_command(
  OUTPUT "${FUZZY_STUDIO_ASSETS_CPP}"
  COMMAND "${CMAKE_COMMAND}" "-DINPUT_DIR=${FUZZY_STUDIO_DIR}/web" "-DNAMES=${FUZZY_STUDIO_WEB_NAMES}"
          "-DOUTPUT=${FUZZY_STUDIO_ASSETS_CPP}" -P "${FUZZY_STUDIO_DIR}/embed_assets.cmake"
  DEPENDS ${FUZZY_STUDIO_WEB_PATHS} "${FUZZY_STUDIO_DIR}/embed_assets.cmake"
  COMMENT "Embedding the studio page" VERBATIM)
target_sources(fuzzy_cli PRIVATE
  "${FUZZY_STUDIO_DIR}/studio_command.cpp"
  "${FUZZY_STUDIO_DIR}/studio_session.cpp"
  "${FUZZY_STUDIO_DIR}/atomic_file.cpp"
  "${FUZZY_STUDIO_DIR}/text_patch.cpp"
  "${FUZZY_STUDIO_ASSETS_CPP}")
target_include_directories(fuzzy_cli PRIVATE "${FUZZY_STUDIO_DIR}")
target_link_libraries(fuzzy_cli PRIVATE PkgConfig::FUZZY_HTTPLIB nlohmann_json::nlohmann_json)
