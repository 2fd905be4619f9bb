add_executable(coreTests DictionaryTest.cpp SelectionTest.cpp CaseTest.cpp ArgListTest.cpp TimeLeftTest.cpp)
target_link_libraries(coreTests PRIVATE softgrain::core GTest::gtest_main)
gtest_discover_tests(coreTests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
softgrain_test_labels(coreTests unit)
