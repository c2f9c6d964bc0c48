# Benchmarks: plain executables that print a table and write CSV (see each file's header).
add_executable(bench_tree bench_tree.cpp)
target_link_libraries(bench_tree PRIVATE aoctomap::core aoctomap_octomap aoctomap_warnings)
target_compile_definitions(bench_tree PRIVATE AOCTOMAP_DATA_DIR="${AOCTOMAP_DATA_DIR}")
add_executable(bench_grid_search bench_grid_search.cpp)
target_link_libraries(bench_grid_search PRIVATE aoctomap::planners aoctomap::core aoctomap_warnings)
target_compile_definitions(bench_grid_search PRIVATE AOCTOMAP_DATA_DIR="${AOCTOMAP_DATA_DIR}")
