# import aoctomap: the extension module _aoctomap (pybind11) and the pure-Python package around it,
# laid out in <build>/python/aoctomap so that PYTHONPATH=<build>/python imports it from the build
# tree, and installed into <prefix>/${AOCTOMAP_PYTHON_INSTALL_DIR}.
# NO_EXTRAS: no link-time optimisation (the libraries it links are built without it).
pybind11_add_module(_aoctomap MODULE NO_EXTRAS
  src/module.cpp
  src/arrays.cpp
  src/tree_bindings.cpp
  src/grid_bindings.cpp
  src/planning_bindings.cpp
  src/io_bindings.cpp
  src/downsampling_bindings.cpp
  src/scenes_bindings.cpp
  src/online_bindings.cpp
  src/experiment_bindings.cpp
)
target_link_libraries(_aoctomap PRIVATE aoctomap::core aoctomap::scenes aoctomap::cgal aoctomap::online aoctomap::planners
                      aoctomap_experiment TBB::tbb aoctomap_warnings)
target_compile_definitions(_aoctomap PRIVATE AOCTOMAP_VERSION="${PROJECT_VERSION}")
set(package_dir ${CMAKE_BINARY_DIR}/python/aoctomap)
set_target_properties(_aoctomap PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})

# The Python sources are copied beside the module at build time (a symlinked tree would let an
# editable checkout and the module disagree after a rebuild of only one of them).
set(package_files __init__.py __init__.pyi _aoctomap.pyi sweep.py py.typed)
set(copied)
foreach(file IN LISTS package_files)
  add_custom_command(OUTPUT ${package_dir}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/aoctomap/${file} ${package_dir}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/aoctomap/${file})
  list(APPEND copied ${package_dir}/${file})
endforeach()
add_custom_target(aoctomap_python_files ALL DEPENDS ${copied})
add_dependencies(_aoctomap aoctomap_python_files)

install(TARGETS _aoctomap LIBRARY DESTINATION ${AOCTOMAP_PYTHON_INSTALL_DIR}/aoctomap)
install(FILES ${copied} DESTINATION ${AOCTOMAP_PYTHON_INSTALL_DIR}/aoctomap)
