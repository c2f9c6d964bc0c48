# All dependencies are Debian 12 packages (scripts/install-deps.sh installs them).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(TBB REQUIRED)
find_package(liblzf REQUIRED)
find_package(PNG REQUIRED)
find_package(Freetype REQUIRED)
find_package(octomap REQUIRED)
find_package(CGAL REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)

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
