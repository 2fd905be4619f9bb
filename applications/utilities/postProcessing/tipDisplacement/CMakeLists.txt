# The shared computations live in libraries/postProcessing; the top-level CMakeLists lists only
# the solver libraries, so the first post-processing application to be configured adds it.
add_executable(tipDisplacement tipDisplacement.cpp)
target_link_libraries(tipDisplacement PRIVATE softgrain::postProcessing)
