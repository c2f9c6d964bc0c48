# An outside project built against an installed aoctomap: the package config, its version check,
# its components and the exported targets are what this exercises (tests/CMakeLists.txt runs it).
cmake_minimum_required(VERSION 3.22)
project(aoctomap_cmake_export LANGUAGES CXX)
# OMPL 1.5 and ROS 2 Humble users build as C++17; run.sh builds this as 17 and as 20.
set(CMAKE_CXX_STANDARD 17 CACHE STRING "The C++ standard this outside project builds with")
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(AOCTOMAP_WANTED_VERSION 0.1 CACHE STRING "The aoctomap version to ask for")
find_package(aoctomap ${AOCTOMAP_WANTED_VERSION} REQUIRED COMPONENTS ompl cgal scenes online)
add_executable(outside_app outside_app.cpp)
target_link_libraries(outside_app PRIVATE aoctomap::ompl aoctomap::cgal aoctomap::scenes aoctomap::online)
