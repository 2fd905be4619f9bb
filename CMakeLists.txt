# softgrain: coupled DEM-FEM toolkit for particle-filled soft gripper fingers.
cmake_minimum_required(VERSION 3.20)
project(softgrain LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
add_compile_options(-Wall -Wextra)

option(SOFTGRAIN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SOFTGRAIN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Executables go where etc/bashrc puts them on PATH.
set(SOFTGRAIN_BIN_DIR ${CMAKE_SOURCE_DIR}/platform/bin CACHE PATH "Where executables are installed for etc/bashrc")
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${SOFTGRAIN_BIN_DIR})

include(cmake/Dependencies.cmake)

# Version string shown in every banner (git describe, or the project version outside git).
execute_process(COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${CMAKE_SOURCE_DIR} OUTPUT_VARIABLE SOFTGRAIN_GIT_VERSION
  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SOFTGRAIN_GIT_VERSION)
  set(SOFTGRAIN_GIT_VERSION ${PROJECT_VERSION})
endif()

enable_testing()

foreach(lib core mesh io dem fem coupling postProcessing)
  if(EXISTS ${CMAKE_SOURCE_DIR}/libraries/${lib}/CMakeLists.txt)
    add_subdirectory(libraries/${lib})
  endif()
endforeach()

add_subdirectory(applications)

if(EXISTS ${CMAKE_SOURCE_DIR}/tests/CMakeLists.txt)
  add_subdirectory(tests)
endif()

# Benchmarks: built on request only (EXCLUDE_FROM_ALL), never by CI.
add_subdirectory(benchmarks)
