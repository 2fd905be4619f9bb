# libFuzzer targets, built only when clang is the compiler (tests/fuzz/README.md):
#   CXX=clang++ cmake -S . -B build-fuzz ... && cmake --build build-fuzz --target fuzzDictionary fuzzMsh fuzzParticles
# Every compiler builds the same targets as replayers of the committed corpus (replayCorpus.cpp
# gives them a main), run as ctest fuzz.replay.*: each crash the fuzzers found stays fixed, also
# under -DSOFTGRAIN_SANITIZE=ON.
set(fuzz_targets fuzzDictionary fuzzMsh fuzzParticles)
set(fuzz_libraries_fuzzDictionary softgrain::core)
set(fuzz_libraries_fuzzMsh softgrain::mesh)
set(fuzz_libraries_fuzzParticles softgrain::io softgrain::coupling)
set(fuzz_corpus_fuzzDictionary dictionary)
set(fuzz_corpus_fuzzMsh msh)
set(fuzz_corpus_fuzzParticles particles)
foreach(target ${fuzz_targets})
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_executable(${target} ${target}.cpp)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(${target} PRIVATE ${fuzz_libraries_${target}})
  endif()
  set(replay ${target}Replay)
  add_executable(${replay} ${target}.cpp replayCorpus.cpp)
  target_link_libraries(${replay} PRIVATE ${fuzz_libraries_${target}})
  add_test(NAME fuzz.replay.${fuzz_corpus_${target}}
           COMMAND ${replay} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${fuzz_corpus_${target}})
  set_tests_properties(fuzz.replay.${fuzz_corpus_${target}} PROPERTIES TIMEOUT 120 LABELS "unit;fast")
endforeach()

# The readers' edge cases the fuzzer is blind to, and its seeds checked to be complete files.
add_executable(stateFileReaderTests StateFileReadersTest.cpp)
target_link_libraries(stateFileReaderTests PRIVATE softgrain::io softgrain::coupling GTest::gtest_main)
target_compile_definitions(stateFileReaderTests PRIVATE FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/corpus")
gtest_discover_tests(stateFileReaderTests DISCOVERY_TIMEOUT 30)
softgrain_test_labels(stateFileReaderTests unit)
