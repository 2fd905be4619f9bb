add_executable(demFemSolver demFemSolver.cpp)
target_link_libraries(demFemSolver PRIVATE softgrain::coupling)
