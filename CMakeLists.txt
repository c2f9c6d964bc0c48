cmake_minimum_required(VERSION 3.22)
project(aoctomap VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in <build>/bin, libraries in <build>/lib.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(AOCTOMAP_BUILD_TESTS "Build the GoogleTest suite" ON)
option(AOCTOMAP_BUILD_DEMOS "Build the demos" ON)
option(AOCTOMAP_BUILD_BENCH "Build the benchmarks" ON)
option(AOCTOMAP_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(AOCTOMAP_FUZZ "Build the libFuzzer targets (clang; everything instrumented for ASan + UBSan)" OFF)
option(AOCTOMAP_TSAN "Build with ThreadSanitizer (for test_threads)" OFF)
option(AOCTOMAP_PYTHON "Build the Python module (import aoctomap) when pybind11 and Python are present" ON)
set(AOCTOMAP_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "The full public data set (Moving AI maps, point clouds) for the long tests and the benchmarks; tests/data holds the subset the other tests use")

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(AoctomapWarnings)
include(BuildDependencies)

if(AOCTOMAP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "AOCTOMAP_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(AOCTOMAP_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(AOCTOMAP_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(src)
add_subdirectory(planners)
add_subdirectory(apps)
include(PythonModule)
if(AOCTOMAP_BUILD_DEMOS)
  add_subdirectory(demos)
endif()
if(AOCTOMAP_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(AOCTOMAP_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(AOCTOMAP_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# cmake --install: the libraries, their headers, the command-line tool and a package config, so
# that an outside project does find_package(aoctomap REQUIRED COMPONENTS ompl) and links
# aoctomap::ompl (tests/cmake_export is such a project).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(AOCTOMAP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/aoctomap)
install(TARGETS aoctomap_core aoctomap_scenes aoctomap_render aoctomap_cgal aoctomap_online aoctomap_planners aoctomap_ompl EXPORT aoctomapTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS aoctomap RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ planners/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT aoctomapTargets NAMESPACE aoctomap:: DESTINATION ${AOCTOMAP_CMAKE_DIR})
configure_package_config_file(cmake/aoctomapConfig.cmake.in ${CMAKE_BINARY_DIR}/aoctomapConfig.cmake
                              INSTALL_DESTINATION ${AOCTOMAP_CMAKE_DIR})
# 0.x: a minor version may break the interface, so only the same minor version is compatible.
write_basic_package_version_file(${CMAKE_BINARY_DIR}/aoctomapConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/aoctomapConfig.cmake ${CMAKE_BINARY_DIR}/aoctomapConfigVersion.cmake
              cmake/aoctomapDependencies.cmake DESTINATION ${AOCTOMAP_CMAKE_DIR})

# pkg-config files for builds without CMake, one per library.
file(RELATIVE_PATH PC_TO_PREFIX "/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/")
string(REGEX REPLACE "/$" "" PC_TO_PREFIX "${PC_TO_PREFIX}")
foreach(pc IN ITEMS
    "core|aoctomap_core|eigen3 tbb octomap liblzf||tree, grid, mapping and I/O"
    "scenes|aoctomap_scenes|aoctomap-core tbb||the seeded Perlin maps and shapes scenes"
    "render|aoctomap_render|aoctomap-core libpng freetype2||PNG pictures of maps, paths and plots"
    "cgal|aoctomap_cgal|aoctomap-core gmpxx gmp mpfr||convex hulls and hull downsampling"
    "online|aoctomap_online|aoctomap-core aoctomap-cgal||map updates from scans with free-space clearing"
    "planners|aoctomap_planners|aoctomap-core||JPS, A* and the grid planner"
    "ompl|aoctomap_ompl|aoctomap-planners ompl fcl||the OMPL planner and validity checkers")
  string(REPLACE "|" ";" fields "${pc}")
  list(GET fields 0 component)
  list(GET fields 1 PC_LIBRARY)
  list(GET fields 2 PC_REQUIRES)
  list(GET fields 3 PC_LIBS)
  list(GET fields 4 PC_DESCRIPTION)
  set(PC_NAME aoctomap-${component})
  set(PC_DESCRIPTION "aoctomap: ${PC_DESCRIPTION}")
  configure_file(cmake/aoctomap.pc.in ${CMAKE_BINARY_DIR}/pkgconfig/${PC_NAME}.pc @ONLY)
  install(FILES ${CMAKE_BINARY_DIR}/pkgconfig/${PC_NAME}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
endforeach()
