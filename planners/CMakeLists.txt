# aoctomap::planners: grid search (JPS, A*) and the planning pipeline, on the core only.
# aoctomap::ompl: the OMPL side (planner, validity checkers, FCL robots).
# aoctomap::ompl is a header-less placeholder until the OMPL work lands; it already carries its
# dependencies so users and demos can link the final name.
add_library(aoctomap_planners
  src/search/grid_search.cpp
  src/search/astar.cpp
  src/search/jps_rules.cpp
  src/search/jps.cpp
  src/search/movingai_grid.cpp
  src/planning/path_check.cpp
  src/planning/grid_planner.cpp
)
add_library(aoctomap::planners ALIAS aoctomap_planners)
set_target_properties(aoctomap_planners PROPERTIES OUTPUT_NAME aoctomap_planners EXPORT_NAME planners)
target_include_directories(aoctomap_planners
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(aoctomap_planners PUBLIC aoctomap::core PRIVATE aoctomap_warnings)

add_library(aoctomap_ompl INTERFACE)
add_library(aoctomap::ompl ALIAS aoctomap_ompl)
target_link_libraries(aoctomap_ompl INTERFACE aoctomap::planners aoctomap_ompl_imported fcl)
