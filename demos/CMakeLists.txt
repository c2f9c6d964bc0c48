add_executable(tree_basics tree_basics.cpp)
target_link_libraries(tree_basics PRIVATE aoctomap::planners)
add_executable(grid_mappings grid_mappings.cpp)
target_link_libraries(grid_mappings PRIVATE aoctomap::core)
