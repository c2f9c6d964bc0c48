# Dependencies of the build: those of the libraries (shared with the installed package config),
# and Boost.Program_options for the command-line tool.
include(${CMAKE_CURRENT_LIST_DIR}/aoctomapDependencies.cmake)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
# find_dependency() does not stop a top-level configure; say which package is missing here.
foreach(package IN ITEMS Eigen3 TBB liblzf PNG Freetype octomap CGAL fcl ompl)
  if(NOT ${package}_FOUND)
    message(FATAL_ERROR "aoctomap needs ${package}: run scripts/install-deps.sh (Debian packages)")
  endif()
endforeach()
