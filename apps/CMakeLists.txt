add_executable(aoctomap
  aoctomap/main.cpp
  aoctomap/cli.cpp
  aoctomap/command_info.cpp
  aoctomap/command_convert.cpp
  aoctomap/command_scenes.cpp
  aoctomap/command_tree.cpp
  aoctomap/command_movingai.cpp
  aoctomap/command_plan.cpp
  aoctomap/command_experiment.cpp
  aoctomap/command_downsample.cpp
  aoctomap/plan_scene.cpp
  aoctomap/pictures.cpp
)
target_link_libraries(aoctomap PRIVATE aoctomap::core Boost::program_options aoctomap_warnings)
target_link_libraries(aoctomap PRIVATE aoctomap::planners aoctomap::cgal)
