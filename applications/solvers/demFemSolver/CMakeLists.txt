add_executable(demFemSolver demFemSolver.cpp StartState.cpp TimeDirectories.cpp TimeLoop.cpp RunHistory.cpp RunReport.cpp)
target_link_libraries(demFemSolver PRIVATE softgrain::coupling softgrain::postProcessing)
