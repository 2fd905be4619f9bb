add_executable(setDict setDict.cpp)
target_link_libraries(setDict PRIVATE softgrain::core)
