# Tests of the case tools (scripts and small applications) run as a user would.
add_test(NAME caseSweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/caseSweep_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/caseSweep)
set_tests_properties(caseSweep PROPERTIES TIMEOUT 300 LABELS "reliability;slow")
set_tests_properties(caseSweep PROPERTIES ENVIRONMENT "SOFTGRAIN_BIN=${SOFTGRAIN_BIN_DIR}")
# packParticles on a small finger: counts, solid fraction, overlaps from 0/particles; refusals.
add_test(NAME packParticles COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/packParticles_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/packParticles)
set_tests_properties(packParticles PROPERTIES TIMEOUT 600 ENVIRONMENT "SOFTGRAIN_BIN=${SOFTGRAIN_BIN_DIR}" LABELS "reliability;slow")
# A stiff wall contact law cuts the coupling step (demFemSolver), on the shortened default finger.
add_test(NAME wallContactStep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/wallContactStep_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/wallContactStep)
set_tests_properties(wallContactStep PROPERTIES TIMEOUT 600 ENVIRONMENT "SOFTGRAIN_BIN=${SOFTGRAIN_BIN_DIR}" LABELS "reliability;slow")
# demFemSolver's equilibrium report: a run stopped during the actuation ramp is not in equilibrium.
add_test(NAME equilibriumReport COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/equilibriumReport_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/equilibriumReport)
set_tests_properties(equilibriumReport PROPERTIES TIMEOUT 300 ENVIRONMENT "SOFTGRAIN_BIN=${SOFTGRAIN_BIN_DIR}" LABELS "reliability;slow")
# demFemSolver warns when the membrane's motion does not die out in the hold (the vacuum finger at a long coupling interval).
add_test(NAME heldRinging COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/heldRinging_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/heldRinging)
set_tests_properties(heldRinging PROPERTIES TIMEOUT 600 ENVIRONMENT "SOFTGRAIN_BIN=${SOFTGRAIN_BIN_DIR}" LABELS "reliability;slow")
# setDict sets a value in the file's own text (comments kept), or says it rewrote the file.
add_test(NAME setDict COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setDict_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/setDict)
set_tests_properties(setDict PROPERTIES TIMEOUT 60 ENVIRONMENT "SOFTGRAIN_BIN=${SOFTGRAIN_BIN_DIR}" LABELS "reliability;fast")
# demFemSolver -latestTime continues an expansion run (growing particles) byte for byte.
add_test(NAME expansionRestart COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/expansionRestart_test.sh ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/expansionRestart)
set_tests_properties(expansionRestart PROPERTIES TIMEOUT 600 ENVIRONMENT "SOFTGRAIN_BIN=${SOFTGRAIN_BIN_DIR}" LABELS "reliability;slow")
