add_executable(benderTheory benderTheory.cpp)
target_link_libraries(benderTheory PRIVATE softgrain::postProcessing)
