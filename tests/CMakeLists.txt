find_package(GTest REQUIRED)
include(GoogleTest)

# aoctomap_add_test(<name> [LABEL <label>] <sources...>): one GoogleTest executable per folder of
# the code. The `long` label marks the long suite (full data set; scripts/test.sh --long).
function(aoctomap_add_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "LABEL" "")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE aoctomap::scenes aoctomap::render aoctomap::core GTest::gtest_main GTest::gmock aoctomap_warnings)
  target_compile_definitions(${name} PRIVATE
    AOCTOMAP_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    AOCTOMAP_DATA_DIR="${AOCTOMAP_DATA_DIR}"
    AOCTOMAP_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
    AOCTOMAP_TEST_TMP="${CMAKE_BINARY_DIR}/test-tmp"
    AOCTOMAP_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/regressions")
  # Tests also reach the library's internal headers (src/) to test them directly.
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  if(arg_LABEL)
    # The prefix keeps the names apart from the same tests in another executable: ctest sets
    # properties by name.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${arg_LABEL}:" PROPERTIES LABELS ${arg_LABEL})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/test-tmp)
aoctomap_add_test(test_io
  io/test_text_scanner.cpp
  io/test_point_cloud_readers.cpp
  io/test_point_cloud_roundtrip.cpp
  io/test_point_cloud_malformed.cpp
  io/test_movingai.cpp
  io/test_staged_movingai.cpp
  io/test_staged_clouds.cpp
  io/test_scan_sequence.cpp
)
target_link_libraries(test_io PRIVATE aoctomap_octomap)
aoctomap_add_test(test_scenes scenes/test_perlin_map.cpp scenes/test_shapes_scene.cpp scenes/test_range_sensor.cpp
  scenes/test_moving_obstacles.cpp)
target_link_libraries(test_scenes PRIVATE TBB::tbb)
aoctomap_add_test(test_render render/test_image.cpp)
target_link_libraries(test_render PRIVATE PNG::PNG)
aoctomap_add_test(test_cli apps/test_cli.cpp apps/test_determinism.cpp apps/test_statistics.cpp apps/test_online_cli.cpp)
add_dependencies(test_cli aoctomap)
aoctomap_add_test(test_grid grid/test_occupancy_grid.cpp grid/test_grid_mapping.cpp grid/test_adaptive_mapping.cpp)
aoctomap_add_test(test_tree tree/test_adaptive_tree.cpp tree/test_tree_octomap.cpp)
target_link_libraries(test_tree PRIVATE aoctomap_octomap)
aoctomap_add_test(test_online online/test_scan_update.cpp online/test_grid_updates.cpp online/test_ray_index.cpp)
target_link_libraries(test_online PRIVATE aoctomap::online aoctomap::planners aoctomap::cgal)
aoctomap_add_test(test_geometry geometry/test_convex_hull.cpp geometry/test_exact_orientation.cpp)
target_link_libraries(test_geometry PRIVATE aoctomap::cgal)
aoctomap_add_test(test_downsampling downsampling/test_hull_downsampling.cpp downsampling/test_baselines.cpp
  downsampling/test_downsample_cli.cpp)
target_link_libraries(test_downsampling PRIVATE aoctomap::cgal)
add_dependencies(test_downsampling aoctomap)
aoctomap_add_test(test_search search/test_grid_search.cpp search/test_jps_rules.cpp search/test_jps_differential.cpp search/test_movingai_optimal.cpp
  search/test_hashed_workspace.cpp
  search/test_any_angle.cpp)
target_link_libraries(test_search PRIVATE aoctomap::planners)
target_include_directories(test_search PRIVATE ${PROJECT_SOURCE_DIR}/planners/src)
aoctomap_add_test(test_planning planning/test_path_check.cpp planning/test_partitioned_grid.cpp planning/test_grid_planner.cpp
  planning/test_corridor_grid.cpp)
target_link_libraries(test_planning PRIVATE aoctomap::planners)
target_include_directories(test_planning PRIVATE ${PROJECT_SOURCE_DIR}/planners/src)
aoctomap_add_test(test_ompl_bridge ompl/test_ompl_bridge.cpp)
target_link_libraries(test_ompl_bridge PRIVATE aoctomap::ompl)
aoctomap_add_test(test_threads threads/test_thread_safety.cpp)
target_link_libraries(test_threads PRIVATE aoctomap::ompl)
aoctomap_add_test(test_fcl_robot_checker ompl/test_fcl_robot_checker.cpp)
target_link_libraries(test_fcl_robot_checker PRIVATE aoctomap::ompl)
aoctomap_add_test(test_plan_cli planning/test_plan_cli.cpp)
add_dependencies(test_plan_cli aoctomap)
aoctomap_add_test(test_search_cli search/test_movingai_cli.cpp)
add_dependencies(test_search_cli aoctomap)

# The OMPL benchmark's logs through OMPL's own statistics script (Debian package ompl-demos).
if(TARGET ompl_benchmark_perlin AND EXISTS /usr/bin/ompl_benchmark_statistics)
  add_test(NAME OmplBenchmark.LogsLoadIntoOmplBenchmarkStatistics
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ompl/benchmark_statistics.sh $<TARGET_FILE:ompl_benchmark_perlin>
            ${CMAKE_BINARY_DIR}/test-tmp/ompl_benchmark)
endif()

# bench_plan_3d's direct race and its Benchmark harness, whose logs OMPL's statistics script reads.
if(TARGET bench_plan_3d AND EXISTS /usr/bin/ompl_benchmark_statistics)
  add_test(NAME BenchPlan3d.RaceAndBenchmarkLogs
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/ompl/bench_plan_3d_logs.sh $<TARGET_FILE:bench_plan_3d>
            ${CMAKE_BINARY_DIR}/test-tmp/bench_plan_3d)
endif()

# The installed package as an outside project sees it (not under the sanitizers: the installed
# libraries would carry them and the outside project does not).
if(NOT AOCTOMAP_SANITIZE)
  add_test(NAME CmakeExport.OutsideProjectBuildsAgainstTheInstalledPackage
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cmake_export/run.sh ${CMAKE_BINARY_DIR} ${CMAKE_BINARY_DIR}/test-tmp/cmake_export)
endif()

# The Python module's suite (pytest), one ctest per file, against the module in <build>/python.
if(AOCTOMAP_WITH_PYTHON)
  file(GLOB python_tests CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/tests/test_*.py)
  foreach(test_file IN LISTS python_tests)
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME Python.${test_name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/python/tests)
    set_tests_properties(Python.${test_name} PROPERTIES ENVIRONMENT
      "PYTHONPATH=${CMAKE_BINARY_DIR}/python;AOCTOMAP_BIN_DIR=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};AOCTOMAP_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()

# The long suite: the staged-data checks again on the full data set, and the README's optimality
# claims on every staged Moving AI map.
aoctomap_add_test(test_long LABEL long long/test_movingai_long.cpp io/test_staged_movingai.cpp io/test_staged_clouds.cpp)
target_compile_definitions(test_long PRIVATE AOCTOMAP_LONG_SUITE=1)
target_link_libraries(test_long PRIVATE aoctomap::planners)

# tests/data is what its SOURCES.md says: every file listed, every checksum matching.
add_test(NAME TestData.FilesMatchTheirSources
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_data_checksums.sh ${CMAKE_CURRENT_SOURCE_DIR}/data)
# The README's C++ examples are the code of the demos the suite builds.
add_test(NAME Docs.ReadmeExamplesAreTheDemos
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_examples.sh ${PROJECT_SOURCE_DIR})
