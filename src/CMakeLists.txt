# aoctomap::core: tree, grid, mapping and I/O. No OMPL, and no image library: pictures are
# aoctomap::render, the seeded test scenes aoctomap::scenes.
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
  io/scan_sequence.cpp
  grid/occupancy_grid.cpp
  grid/grid_mapping.cpp
  grid/adaptive_mapping.cpp
  grid/mapping_rules.cpp
  grid/partitioned_grid.cpp
  tree/adaptive_tree.cpp
  tree/tree_queries.cpp
  tree/tree_removal.cpp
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
  PRIVATE $<BUILD_INTERFACE:aoctomap_warnings> liblzf::liblzf aoctomap_octomap TBB::tbb)

# aoctomap::scenes: the seeded Perlin maps and 3D shapes scenes, and a simulated range sensor.
add_library(aoctomap_scenes scenes/perlin_map.cpp scenes/shapes_scene.cpp scenes/range_sensor.cpp scenes/moving_obstacles.cpp)
add_library(aoctomap::scenes ALIAS aoctomap_scenes)
set_target_properties(aoctomap_scenes PROPERTIES OUTPUT_NAME aoctomap_scenes EXPORT_NAME scenes)
target_link_libraries(aoctomap_scenes PUBLIC aoctomap_core PRIVATE TBB::tbb $<BUILD_INTERFACE:aoctomap_warnings>)

# aoctomap::render: PNG pictures of maps, grids, paths, plots and meshes (libpng, FreeType).
add_library(aoctomap_render render/image.cpp render/text.cpp render/line_plot.cpp render/mesh_view.cpp)
add_library(aoctomap::render ALIAS aoctomap_render)
set_target_properties(aoctomap_render PROPERTIES OUTPUT_NAME aoctomap_render EXPORT_NAME render)
target_link_libraries(aoctomap_render PUBLIC aoctomap_core PRIVATE PNG::PNG Freetype::Freetype $<BUILD_INTERFACE:aoctomap_warnings>)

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

# aoctomap::online: map updates from a moving sensor's scans, free space cleared along the rays;
# full leaves are compacted by hull downsampling (aoctomap::cgal).
add_library(aoctomap_online online/ray_index.cpp online/scan_update.cpp)
add_library(aoctomap::online ALIAS aoctomap_online)
set_target_properties(aoctomap_online PROPERTIES OUTPUT_NAME aoctomap_online EXPORT_NAME online)
target_link_libraries(aoctomap_online PUBLIC aoctomap_core PRIVATE aoctomap_cgal $<BUILD_INTERFACE:aoctomap_warnings>)
