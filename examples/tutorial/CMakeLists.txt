cmake_minimum_required(VERSION 3.20)
project(heater_tutorial CXX)

find_package(fuzzy CONFIG REQUIRED)

add_executable(evaluate 01_evaluate.cpp)
target_link_libraries(evaluate PRIVATE fuzzy::fuzzy)
