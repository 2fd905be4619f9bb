# Every dependency comes from Debian. When one is missing, stop at configure time with the
# exact apt-get line that installs it.
set(SOFTGRAIN_APT_LINE "apt-get install -y libeigen3-dev libgmsh-dev gmsh libvtk9-dev python3-vtk9 libgtest-dev")

function(softgrain_missing what package)
  message(FATAL_ERROR "softgrain: ${what} not found. Install it with:\n  ${SOFTGRAIN_APT_LINE}\n(the package that provides it: ${package})")
endfunction()

find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  softgrain_missing("Eigen3" libeigen3-dev)
endif()

find_package(OpenMP QUIET)
if(NOT OpenMP_CXX_FOUND)
  softgrain_missing("OpenMP for C++" "gcc (libgomp)")
endif()

# Debian's gmsh ships no CMake config: find its C++ API header and library by hand.
find_path(GMSH_INCLUDE_DIR gmsh.h PATHS /usr/include /usr/local/include)
find_library(GMSH_LIBRARY NAMES gmsh libgmsh.so.4.8 PATHS /usr/lib/x86_64-linux-gnu /usr/lib /usr/local/lib)
if(NOT GMSH_INCLUDE_DIR OR NOT GMSH_LIBRARY)
  softgrain_missing("gmsh C++ API (gmsh.h and libgmsh)" libgmsh-dev)
endif()
add_library(gmsh::gmsh UNKNOWN IMPORTED)
set_target_properties(gmsh::gmsh PROPERTIES IMPORTED_LOCATION ${GMSH_LIBRARY}
  INTERFACE_INCLUDE_DIRECTORIES ${GMSH_INCLUDE_DIR})

find_package(VTK 9 QUIET COMPONENTS CommonCore CommonDataModel CommonTransforms FiltersGeneral FiltersSources IOXML IOLegacy)
if(NOT VTK_FOUND)
  softgrain_missing("VTK 9" libvtk9-dev)
endif()

find_package(GTest QUIET)
if(NOT GTest_FOUND)
  softgrain_missing("GoogleTest" libgtest-dev)
endif()

# Tests read VTK files back with Debian's python3-vtk9, which belongs to the system interpreter
# (not to any other python3 that may come first on PATH).
find_program(SOFTGRAIN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT SOFTGRAIN_PYTHON)
  softgrain_missing("Debian's python3 (for python3-vtk9)" python3-vtk9)
endif()
