add_executable(caseToVTK caseToVTK.cpp)
target_link_libraries(caseToVTK PRIVATE softgrain::postProcessing softgrain::coupling)
