# The packages the aoctomap libraries need, and targets for those whose configs give only variables.
# Used by the build (cmake/BuildDependencies.cmake) and by the installed package config, so an
# outside project sees the same targets. All are Debian 12 packages (scripts/install-deps.sh).
include(CMakeFindDependencyMacro)
find_dependency(Eigen3 3.3 NO_MODULE)
find_dependency(TBB)
find_dependency(liblzf)
find_dependency(PNG)
find_dependency(Freetype)
find_dependency(octomap)
find_dependency(CGAL)
find_dependency(fcl)
find_dependency(ompl)

# octomap's config gives variables, not targets.
if(NOT TARGET aoctomap_octomap)
  add_library(aoctomap_octomap INTERFACE IMPORTED)
  target_include_directories(aoctomap_octomap SYSTEM INTERFACE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(aoctomap_octomap INTERFACE ${OCTOMAP_LIBRARIES})
endif()

# OMPL 1.5's config gives variables, not targets; wrap them (lowercase find name, see NOTES).
if(NOT TARGET aoctomap_ompl_imported)
  add_library(aoctomap_ompl_imported INTERFACE IMPORTED)
  target_include_directories(aoctomap_ompl_imported SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(aoctomap_ompl_imported INTERFACE ${OMPL_LIBRARIES})
endif()
