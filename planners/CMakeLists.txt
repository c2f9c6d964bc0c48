# aoctomap::planners: grid search (JPS, A*) and the planning pipeline, on the core only.
# aoctomap::ompl: the OMPL side (planner, validity checkers, FCL robots).
add_library(aoctomap_planners
  src/search/grid_search.cpp
  src/search/astar.cpp
  src/search/any_angle.cpp
  src/search/jps_rules.cpp
  src/search/jps.cpp
  src/search/jump_tables.cpp
  src/search/movingai_grid.cpp
  src/planning/path_check.cpp
  src/planning/grid_planner.cpp
  src/planning/corridor_grid.cpp
  src/planning/detour.cpp
)
add_library(aoctomap::planners ALIAS aoctomap_planners)
set_target_properties(aoctomap_planners PROPERTIES OUTPUT_NAME aoctomap_planners EXPORT_NAME planners)
target_include_directories(aoctomap_planners
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(aoctomap_planners PUBLIC aoctomap::core PRIVATE $<BUILD_INTERFACE:aoctomap_warnings>)

add_library(aoctomap_ompl
  src/ompl/state_position.cpp
  src/ompl/tree_checkers.cpp
  src/ompl/jps_planner.cpp
  src/ompl/tree_projection.cpp
  src/ompl/fcl_robot_checker.cpp
  src/ompl/rigid_body_motion_validator.cpp
)
add_library(aoctomap::ompl ALIAS aoctomap_ompl)
set_target_properties(aoctomap_ompl PROPERTIES OUTPUT_NAME aoctomap_ompl EXPORT_NAME ompl)
target_include_directories(aoctomap_ompl
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(aoctomap_ompl PUBLIC aoctomap::planners aoctomap_ompl_imported fcl PRIVATE $<BUILD_INTERFACE:aoctomap_warnings>)
