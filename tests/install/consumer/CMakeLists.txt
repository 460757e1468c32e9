# A separate project that uses an installed voxplan through find_package.
cmake_minimum_required(VERSION 3.25)
project(voxplan_consumer LANGUAGES CXX)
find_package(voxplan 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE voxplan::graphs voxplan::io)
