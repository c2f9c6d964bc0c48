# Flag parsing (Boost.Program_options), exit codes, JSON and staged outputs, shared by the
# aoctomap tool and the programs in bench/ and demos/.
add_library(aoctomap_cli STATIC common/cli.cpp)
target_include_directories(aoctomap_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)
target_link_libraries(aoctomap_cli PUBLIC aoctomap::core Boost::program_options PRIVATE aoctomap_warnings)

# The paper's planning experiment, one map at a time: the aoctomap tool and the Python sweep run it.
add_library(aoctomap_experiment STATIC experiment/perlin_experiment.cpp)
target_include_directories(aoctomap_experiment PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/experiment)
target_link_libraries(aoctomap_experiment PUBLIC aoctomap_cli aoctomap::planners PRIVATE aoctomap::scenes aoctomap_warnings)

add_executable(aoctomap
  aoctomap/main.cpp
  aoctomap/command_info.cpp
  aoctomap/command_convert.cpp
  aoctomap/command_scenes.cpp
  aoctomap/command_tree.cpp
  aoctomap/command_movingai.cpp
  aoctomap/command_plan.cpp
  aoctomap/command_online.cpp
  aoctomap/online_loop.cpp
  aoctomap/command_experiment.cpp
  aoctomap/command_downsample.cpp
  aoctomap/plan_scene.cpp
  aoctomap/pictures.cpp
)
target_link_libraries(aoctomap PRIVATE aoctomap_experiment aoctomap_cli aoctomap::scenes aoctomap::render aoctomap::core aoctomap_warnings)
target_link_libraries(aoctomap PRIVATE aoctomap::planners aoctomap::cgal aoctomap::online)
