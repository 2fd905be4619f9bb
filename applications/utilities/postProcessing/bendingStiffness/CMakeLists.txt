# The post-processing library is added by the first post-processing application configured.
add_executable(bendingStiffness bendingStiffness.cpp)
target_link_libraries(bendingStiffness PRIVATE softgrain::postProcessing)
