# Unit and validation tests, one folder per library; each folder adds its own ctest entries.
# Labels, for choosing a tier (README, "Tests"):
#   fast         the quick tests (a few seconds each at most); `ctest -L fast -j2` runs them all in
#                about half a minute
#   slow         the rest: the tutorials, the coupled runs, the long validation runs
#   unit         code against exact expectations (dictionaries, meshes, files, bad input)
#   physics      the mechanics against theory or a reference (dem, fem, coupling, post-processing)
#   reliability  the applications' error messages, faults and restarts
#   tutorial     every tutorial and study, run as a user would (shortened)
include(GoogleTest)
# tests/support: helpers every test folder may use (ScratchDirectory.hpp).
include_directories(${CMAKE_CURRENT_SOURCE_DIR}/support)
# Every test gtest_discover_tests finds in <target> gets the label <kind>, and "slow" where its
# name matches SLOW_REGEX, else "fast". The names exist only once the executable has listed them
# (at ctest time), so the labels are set by a script that ctest includes after the discovered list.
function(softgrain_test_labels target kind)
  cmake_parse_arguments(PARSE_ARGV 2 arg "" "SLOW_REGEX" "")
  set(script "${CMAKE_CURRENT_BINARY_DIR}/${target}_labels.cmake")
  file(WRITE "${script}"
    "set(slow [==[${arg_SLOW_REGEX}]==])\n"
    "foreach(test IN LISTS ${target}_TESTS)\n"
    "  set(speed fast)\n"
    "  if(NOT slow STREQUAL \"\" AND test MATCHES \"\${slow}\")\n"
    "    set(speed slow)\n"
    "  endif()\n"
    "  set_tests_properties(\"\${test}\" PROPERTIES LABELS \"${kind};\${speed}\")\n"
    "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${script}")
endfunction()
foreach(dir core mesh io dem fem coupling postProcessing applications tutorials fuzz reliability)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
