add_executable(holdingForce holdingForce.cpp)
target_link_libraries(holdingForce PRIVATE softgrain::postProcessing softgrain::coupling)
