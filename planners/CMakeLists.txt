# aoctomap::planners: grid search (JPS, A*) and the planning pipeline, on the core only.
# aoctomap::ompl: the OMPL side (planner, validity checkers, FCL robots).
# Both are header-less placeholders until the grid-search and OMPL work lands; they already carry
# their dependencies so users and demos can link the final names.
add_library(aoctomap_planners INTERFACE)
add_library(aoctomap::planners ALIAS aoctomap_planners)
target_link_libraries(aoctomap_planners INTERFACE aoctomap::core)

add_library(aoctomap_ompl INTERFACE)
add_library(aoctomap::ompl ALIAS aoctomap_ompl)
target_link_libraries(aoctomap_ompl INTERFACE aoctomap::planners aoctomap_ompl_imported fcl)
