add_executable(couplingTests CoupledSolverTest.cpp ObjectInputTest.cpp)
target_link_libraries(couplingTests PRIVATE softgrain::coupling GTest::gtest_main)
target_compile_definitions(couplingTests PRIVATE GRIPPER_MESH_EXE="$<TARGET_FILE:gripperMesh>")
add_dependencies(couplingTests gripperMesh)
gtest_discover_tests(couplingTests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600)
softgrain_test_labels(couplingTests physics SLOW_REGEX "^CoupledSolver\\.(EqualFill|RestartFromFiles|SoftPlateSinks)")

# The stability map's failure detection (docs/stabilityMap.md).
add_executable(stabilityDetectionTests StabilityDetectionTest.cpp)
target_link_libraries(stabilityDetectionTests PRIVATE softgrain::coupling GTest::gtest_main)
gtest_discover_tests(stabilityDetectionTests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600)
softgrain_test_labels(stabilityDetectionTests physics SLOW_REGEX "^StabilityDetection\\.(HourglassModes|CollapsingMembrane|MassScaled)")

# The membrane's self-contact detection (fem/SurfaceSelfContact) in the coupled solver, and its
# cost against a FEM step on the default finger.
add_executable(selfContactTests SelfContactTest.cpp)
target_link_libraries(selfContactTests PRIVATE softgrain::coupling GTest::gtest_main)
target_compile_definitions(selfContactTests PRIVATE GRIPPER_MESH_EXE="$<TARGET_FILE:gripperMesh>" SOFTGRAIN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(selfContactTests gripperMesh)
gtest_discover_tests(selfContactTests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600)
softgrain_test_labels(selfContactTests physics SLOW_REGEX "^SelfContact\\.DefaultFinger")

# Equilibrium by force residual (the membrane's out-of-balance force, the particles' net force).
add_executable(equilibriumTests EquilibriumTest.cpp)
target_link_libraries(equilibriumTests PRIVATE softgrain::coupling GTest::gtest_main)
gtest_discover_tests(equilibriumTests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} DISCOVERY_TIMEOUT 30 PROPERTIES TIMEOUT 600)
softgrain_test_labels(equilibriumTests physics SLOW_REGEX ".")

# The coupled solver's thread-count independence (controlDict `deterministic yes`): the shortened
# default case on 2 threads and on 1, every time directory's files compared byte for byte.
add_test(NAME coupling.threadCountIndependence
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/thread_count_independence.sh ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/threadCountIndependence)
set_tests_properties(coupling.threadCountIndependence PROPERTIES TIMEOUT 300 ENVIRONMENT "SOFTGRAIN_BIN=${SOFTGRAIN_BIN_DIR}" LABELS "physics;slow")
