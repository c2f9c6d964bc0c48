add_executable(tree_basics tree_basics.cpp)
target_link_libraries(tree_basics PRIVATE aoctomap::core)
