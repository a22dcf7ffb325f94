# An unrelated project that uses the installed fuzzy package, as a user would.
cmake_minimum_required(VERSION 3.20)
project(fuzzy_consumer LANGUAGES CXX)
find_package(fuzzy 0.1 CONFIG REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fuzzy::fuzzy)
