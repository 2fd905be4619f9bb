# Post-processing tests: the library's computations directly, and the utilities end to end on
# synthetic cases (gripperMesh's mesh moved by a known motion; see SyntheticCase.hpp).
add_executable(postProcessingTests SyntheticCase.cpp TipAndVolumeTest.cpp BenderTheoryTest.cpp PlotCaseTest.cpp ElementStrainTest.cpp HoldingForceTest.cpp)
target_link_libraries(postProcessingTests PRIVATE softgrain::postProcessing GTest::gtest_main)
target_compile_definitions(postProcessingTests PRIVATE
  GRIPPER_MESH_EXE="$<TARGET_FILE:gripperMesh>"
  TIP_DISPLACEMENT_EXE="$<TARGET_FILE:tipDisplacement>"
  CHAMBER_VOLUME_EXE="$<TARGET_FILE:chamberVolume>"
  BENDER_THEORY_EXE="$<TARGET_FILE:benderTheory>"
  PLOT_CASE_EXE="$<TARGET_FILE:plotCase>")
add_dependencies(postProcessingTests gripperMesh tipDisplacement chamberVolume benderTheory caseToVTK plotCase)
gtest_discover_tests(postProcessingTests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 30)
softgrain_test_labels(postProcessingTests physics)

# caseToVTK's files read back with VTK's own XML readers (Debian's python3 with python3-vtk9).
add_test(NAME postProcessing.caseToVTKReadBack
         COMMAND ${SOFTGRAIN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/vtk_read_back.py $<TARGET_FILE:gripperMesh> $<TARGET_FILE:caseToVTK>
                 ${CMAKE_CURRENT_BINARY_DIR}/caseToVTKReadBack)
set_tests_properties(postProcessing.caseToVTKReadBack PROPERTIES LABELS "unit;fast")

# bendingStiffness: the measurement, its input errors, and the second stage through demFemSolver
# on a FEM-only cantilever against beam theory (about 30 s of one core).
add_executable(bendingStiffnessTests SyntheticCase.cpp BendingStiffnessTest.cpp)
target_link_libraries(bendingStiffnessTests PRIVATE softgrain::postProcessing GTest::gtest_main)
target_compile_definitions(bendingStiffnessTests PRIVATE
  GRIPPER_MESH_EXE="$<TARGET_FILE:gripperMesh>"
  DEM_FEM_SOLVER_EXE="$<TARGET_FILE:demFemSolver>"
  BENDING_STIFFNESS_EXE="$<TARGET_FILE:bendingStiffness>")
add_dependencies(bendingStiffnessTests gripperMesh demFemSolver bendingStiffness)
gtest_discover_tests(bendingStiffnessTests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 30
                     PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_NUM_THREADS=1)
softgrain_test_labels(bendingStiffnessTests physics SLOW_REGEX "^BendingStiffness\\.Cantilever")

# renderCase on a scene of known sizes, headless (it runs itself under xvfb-run): the particles
# at their true radius in their chamber's colour, a motion on screen as in space, the side-by-side
# picture and the animation.
add_test(NAME postProcessing.renderCaseTrueSizes
         COMMAND ${SOFTGRAIN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/render_case_test.py ${SOFTGRAIN_BIN_DIR}/renderCase
                 ${CMAKE_CURRENT_BINARY_DIR}/renderCaseTrueSizes)
set_tests_properties(postProcessing.renderCaseTrueSizes PROPERTIES TIMEOUT 120 ENVIRONMENT "DISPLAY=" LABELS "unit;slow")
