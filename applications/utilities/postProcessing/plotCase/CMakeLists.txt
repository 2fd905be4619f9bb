add_executable(plotCase plotCase.cpp)
target_link_libraries(plotCase PRIVATE softgrain::postProcessing)
