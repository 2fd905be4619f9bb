# The shared computations live in libraries/postProcessing; the top-level CMakeLists lists only
# the solver libraries, so the first post-processing application to be configured adds it.
if(NOT TARGET softgrain_postProcessing)
  add_subdirectory(${CMAKE_SOURCE_DIR}/libraries/postProcessing ${CMAKE_BINARY_DIR}/libraries/postProcessing)
endif()
add_executable(tipDisplacement tipDisplacement.cpp)
target_link_libraries(tipDisplacement PRIVATE softgrain::postProcessing)
