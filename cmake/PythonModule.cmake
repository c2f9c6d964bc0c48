# The Python module (python/), when AOCTOMAP_PYTHON is on and pybind11 and Python's headers are
# found. Not under the sanitizers: an uninstrumented interpreter cannot load an instrumented module.
set(AOCTOMAP_WITH_PYTHON OFF)
if(AOCTOMAP_PYTHON AND NOT AOCTOMAP_SANITIZE AND NOT AOCTOMAP_FUZZ AND NOT AOCTOMAP_TSAN)
  # Debian's interpreter by default: numpy, Open3D and Dask come from its packages
  # (-DPython3_EXECUTABLE=... picks another).
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG QUIET)
  if(Python3_FOUND AND pybind11_FOUND)
    set(AOCTOMAP_WITH_PYTHON ON)
    # Relative to the install prefix, as the interpreter lays out a prefix (lib/python3.X/site-packages).
    execute_process(COMMAND ${Python3_EXECUTABLE} -c
                            "import sysconfig; print(sysconfig.get_path('platlib', 'posix_prefix', {'platbase': '/P', 'base': '/P'})[3:])"
                    OUTPUT_VARIABLE python_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
    set(AOCTOMAP_PYTHON_INSTALL_DIR "${python_platlib}" CACHE STRING "Where cmake --install puts the aoctomap package, under the prefix")
    add_subdirectory(python)
    message(STATUS "aoctomap: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")
  else()
    message(STATUS "aoctomap: no Python module (needs pybind11-dev and python3-dev: scripts/install-deps.sh)")
  endif()
endif()
