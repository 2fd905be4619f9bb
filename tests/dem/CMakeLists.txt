# Validation and unit tests of softgrain::dem; each test names its reference and tolerance.
file(GLOB dem_test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*Test.cpp)
add_executable(dem_tests ${dem_test_sources})
target_link_libraries(dem_tests PRIVATE softgrain::dem GTest::gtest_main)
set_target_properties(dem_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
gtest_discover_tests(dem_tests TEST_PREFIX "dem." DISCOVERY_TIMEOUT 60)
softgrain_test_labels(dem_tests physics SLOW_REGEX "^dem\\.(ParticleAccess|Determinism\\.OneAndTwoThreads)")

