# FEM validation and unit tests (issue 4). Each validation test names its reference and tolerance.
file(GLOB fem_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
add_executable(fem_tests ${fem_test_sources})
target_link_libraries(fem_tests PRIVATE softgrain::fem GTest::gtest_main)
target_include_directories(fem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(fem_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
# One OpenMP thread unless a test asks for more (the determinism test does): on a shared CI
# machine idle OpenMP workers spinning between small parallel regions cost more than they give.
gtest_discover_tests(fem_tests TEST_PREFIX "fem." DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 240 ENVIRONMENT "OMP_NUM_THREADS=1")
softgrain_test_labels(fem_tests physics SLOW_REGEX "^fem\\.(ObjectContact\\.ABlock|ObjectHertz\\.|Locking|Bilayer\\.|Cantilever\\.(Large|Tied)|UniaxialStretch\\.|Methods/ScaledMass\\.KeepsTheFirstBendingPeriod|Formulations/StabilityLimit\\..*fBar)")

