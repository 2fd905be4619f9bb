add_executable(gripperMesh gripperMesh.cpp GripperMesher.cpp)
target_link_libraries(gripperMesh PRIVATE softgrain::core softgrain::mesh softgrain::io gmsh::gmsh OpenMP::OpenMP_CXX)
