add_executable(meshTests GripperMeshTest.cpp GripperLayoutTest.cpp MshReaderTest.cpp)
target_link_libraries(meshTests PRIVATE softgrain::mesh softgrain::core GTest::gtest_main)
target_compile_definitions(meshTests PRIVATE GRIPPER_MESH_EXE="$<TARGET_FILE:gripperMesh>")
add_dependencies(meshTests gripperMesh)
gtest_discover_tests(meshTests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 30)
softgrain_test_labels(meshTests unit SLOW_REGEX "^GripperMeshRefinement")

add_test(NAME mesh.vtkReadBack
           COMMAND ${SOFTGRAIN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/vtk_read_back.py $<TARGET_FILE:gripperMesh> ${CMAKE_CURRENT_BINARY_DIR}/vtkReadBack)
set_tests_properties(mesh.vtkReadBack PROPERTIES LABELS "unit;slow")
