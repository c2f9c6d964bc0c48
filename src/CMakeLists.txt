# aoctomap::core: tree, grid, mapping, I/O and scene generators. No OMPL here.
add_library(aoctomap_core
  error.cpp
  point_cloud.cpp
  memory/huge_page_allocator.cpp
  io/text_scanner.cpp
  io/point_cloud_io.cpp
  io/xyz.cpp
  io/ply.cpp
  io/pcd.cpp
  io/octomap_bt.cpp
  io/movingai.cpp
  io/mesh_io.cpp
  scenes/perlin_map.cpp
  scenes/shapes_scene.cpp
  render/image.cpp
  render/text.cpp
  render/line_plot.cpp
  render/mesh_view.cpp
  grid/occupancy_grid.cpp
  grid/grid_mapping.cpp
  grid/adaptive_mapping.cpp
  grid/mapping_rules.cpp
  grid/partitioned_grid.cpp
  tree/adaptive_tree.cpp
  tree/tree_queries.cpp
  tree/tree_octomap.cpp
  downsampling/baselines.cpp
)
add_library(aoctomap::core ALIAS aoctomap_core)
set_target_properties(aoctomap_core PROPERTIES OUTPUT_NAME aoctomap_core EXPORT_NAME core)
target_include_directories(aoctomap_core
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
# The public headers are C++17 (the library builds as C++20): consumers need no newer standard.
target_compile_features(aoctomap_core PUBLIC cxx_std_17)
target_link_libraries(aoctomap_core
  PUBLIC Eigen3::Eigen
  PRIVATE $<BUILD_INTERFACE:aoctomap_warnings> liblzf::liblzf PNG::PNG Freetype::Freetype aoctomap_octomap TBB::tbb)

# aoctomap::cgal: convex hulls and the downsampling built on them. CGAL stays in this small library,
# out of public headers: it is slow to compile and adds -frounding-math to every file of a target
# that links it.
add_library(aoctomap_cgal geometry/convex_hull.cpp downsampling/hull_downsampling.cpp)
add_library(aoctomap::cgal ALIAS aoctomap_cgal)
set_target_properties(aoctomap_cgal PROPERTIES OUTPUT_NAME aoctomap_cgal EXPORT_NAME cgal)
target_include_directories(aoctomap_cgal
  PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(aoctomap_cgal
  PUBLIC aoctomap_core
  PRIVATE CGAL::CGAL TBB::tbb $<BUILD_INTERFACE:aoctomap_warnings>)
