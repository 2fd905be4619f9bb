# Post-processing tests: the library's computations directly, and the utilities end to end on
# synthetic cases (gripperMesh's mesh moved by a known motion; see SyntheticCase.hpp).
add_executable(postProcessingTests SyntheticCase.cpp TipAndVolumeTest.cpp BenderTheoryTest.cpp)
target_link_libraries(postProcessingTests PRIVATE softgrain::postProcessing GTest::gtest_main)
target_compile_definitions(postProcessingTests PRIVATE
  GRIPPER_MESH_EXE="$<TARGET_FILE:gripperMesh>"
  TIP_DISPLACEMENT_EXE="$<TARGET_FILE:tipDisplacement>"
  CHAMBER_VOLUME_EXE="$<TARGET_FILE:chamberVolume>"
  BENDER_THEORY_EXE="$<TARGET_FILE:benderTheory>")
add_dependencies(postProcessingTests gripperMesh tipDisplacement chamberVolume benderTheory)
gtest_discover_tests(postProcessingTests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 30)
