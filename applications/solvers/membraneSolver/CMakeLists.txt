add_executable(membraneSolver membraneSolver.cpp)
target_link_libraries(membraneSolver PRIVATE softgrain::core softgrain::mesh softgrain::fem)
