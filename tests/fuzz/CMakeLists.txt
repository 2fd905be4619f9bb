# libFuzzer targets, built only when clang is the compiler:
#   CXX=clang++ cmake -S . -B build-fuzz && cmake --build build-fuzz --target fuzzDictionary fuzzMsh
#   build-fuzz/.../fuzzDictionary -max_total_time=600 tests/fuzz/corpus/dictionary
# (see tests/fuzz/README.md).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  foreach(target fuzzDictionary fuzzMsh)
    add_executable(${target} ${target}.cpp)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  endforeach()
  target_link_libraries(fuzzDictionary PRIVATE softgrain::core)
  target_link_libraries(fuzzMsh PRIVATE softgrain::mesh)
endif()
