# The post-processing library is added by the first post-processing application configured.
if(NOT TARGET softgrain_postProcessing)
  add_subdirectory(${CMAKE_SOURCE_DIR}/libraries/postProcessing ${CMAKE_BINARY_DIR}/libraries/postProcessing)
endif()
add_executable(bendingStiffness bendingStiffness.cpp)
target_link_libraries(bendingStiffness PRIVATE softgrain::postProcessing)
