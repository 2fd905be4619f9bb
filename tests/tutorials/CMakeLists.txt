# Every tutorial is also a test: copied to the build tree and run with its Allrun. Tutorials may
# shorten themselves when SOFTGRAIN_TEST=1 (as OpenFOAM's Alltest does).
file(GLOB_RECURSE tutorial_scripts RELATIVE ${CMAKE_SOURCE_DIR}/tutorials CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/tutorials/*/Allrun)
foreach(script ${tutorial_scripts})
  get_filename_component(tutorial ${script} DIRECTORY)
  string(REPLACE "/" "." test_name ${tutorial})
  add_test(NAME tutorial.${test_name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_tutorial.sh ${CMAKE_SOURCE_DIR} ${tutorial} ${CMAKE_CURRENT_BINARY_DIR}/run)
  set_tests_properties(tutorial.${test_name} PROPERTIES TIMEOUT 1200 ENVIRONMENT "SOFTGRAIN_BIN=${SOFTGRAIN_BIN_DIR}" LABELS "tutorial;slow")
endforeach()

# The studies' shared shell functions (tutorials/studies/StudyFunctions): -fill, -packings, -slurm.
add_test(NAME tutorial.studyFunctions COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/studyFunctions_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/studyFunctions)
set_tests_properties(tutorial.studyFunctions PROPERTIES TIMEOUT 60 ENVIRONMENT "SOFTGRAIN_BIN=${SOFTGRAIN_BIN_DIR}" LABELS "tutorial;slow")
