# Reliability (issue 8): a catalogue of bad inputs, one ctest each, every one running a real
# application on a small broken case (reliability.py holds the table; `reliability.py list` gives
# the ids), and fault tests of the solver (faults.py: SIGTERM mid-run and restart, the case lock,
# a full disk, a run over existing results). A case marked disabled in the table is a known
# defect in code this suite does not own; it is registered as reliability.DISABLED_<id> with the DISABLED property, so that ctest lists
# it as not run, and its reason is in the table and in docs/errors.md.
set(reliability_apps gripperMesh packParticles demFemSolver tipDisplacement chamberVolume caseToVTK benderTheory plotCase)
set(reliability_app_args)
foreach(app ${reliability_apps})
  list(APPEND reliability_app_args --app ${app}=$<TARGET_FILE:${app}>)
endforeach()
set(reliability_script ${CMAKE_CURRENT_SOURCE_DIR}/reliability.py)
set(reliability_base ${CMAKE_CURRENT_BINARY_DIR}/base)
set(reliability_work ${CMAKE_CURRENT_BINARY_DIR}/work)

# The base case (coarse mesh, hand-written particles), made once for all the cases.
add_test(NAME reliability.setup COMMAND ${SOFTGRAIN_PYTHON} ${reliability_script} ${reliability_app_args} setup ${reliability_base})
set_tests_properties(reliability.setup PROPERTIES FIXTURES_SETUP reliabilityBase TIMEOUT 120 LABELS "reliability;fast")

set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${reliability_script})
execute_process(COMMAND ${SOFTGRAIN_PYTHON} ${reliability_script} list
                OUTPUT_VARIABLE reliability_cases RESULT_VARIABLE reliability_list_status)
if(NOT reliability_list_status EQUAL 0)
  message(FATAL_ERROR "tests/reliability: '${reliability_script} list' failed")
endif()
string(REPLACE "\n" ";" reliability_cases "${reliability_cases}")
foreach(row ${reliability_cases})
  if(row STREQUAL "")
    continue()
  endif()
  string(REPLACE ":" ";" fields "${row}")
  list(GET fields 0 case_id)
  list(GET fields 1 case_state)
  if(case_state STREQUAL "DISABLED")
    set(test_name reliability.DISABLED_${case_id})
  else()
    set(test_name reliability.${case_id})
  endif()
  add_test(NAME ${test_name}
           COMMAND ${SOFTGRAIN_PYTHON} ${reliability_script} ${reliability_app_args} run ${reliability_base} ${reliability_work} ${case_id})
  # TIMEOUT: the outer guard against a hang (the script's own limit per case is 60 s).
  set_tests_properties(${test_name} PROPERTIES FIXTURES_REQUIRED reliabilityBase TIMEOUT 90 LABELS "reliability;fast")
  if(case_state STREQUAL "DISABLED")
    set_tests_properties(${test_name} PROPERTIES DISABLED TRUE)
  endif()
  list(APPEND reliability_tests ${test_name})
endforeach()

# docs/errors.md is generated from the same table: cmake --build <build> --target reliabilityErrorsDoc
add_custom_target(reliabilityErrorsDoc
  COMMAND ${SOFTGRAIN_PYTHON} ${reliability_script} ${reliability_app_args} doc ${CMAKE_CURRENT_BINARY_DIR}/docBase
          ${CMAKE_CURRENT_BINARY_DIR}/docWork > ${CMAKE_CURRENT_BINARY_DIR}/errors-table.md
  DEPENDS ${reliability_apps}
  COMMENT "Running every reliability case; the table is in ${CMAKE_CURRENT_BINARY_DIR}/errors-table.md")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/faults.py)
  foreach(fault sigtermRestart sigkillRestart secondSolverRefused fullDisk existingResults restartMatchesUninterrupted restartDuringHold restartWithObject)
    add_test(NAME reliability.fault.${fault}
             COMMAND ${SOFTGRAIN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/faults.py ${reliability_app_args} ${fault} ${CMAKE_CURRENT_BINARY_DIR}/faults)
    set_tests_properties(reliability.fault.${fault} PROPERTIES TIMEOUT 180 SKIP_RETURN_CODE 77 LABELS "reliability;fast")
    if(fault MATCHES "sigkillRestart|restartMatchesUninterrupted|restartDuringHold")
      set_tests_properties(reliability.fault.${fault} PROPERTIES LABELS "reliability;slow")
    endif()
    list(APPEND reliability_tests reliability.fault.${fault})
  endforeach()
endif()

# Under the sanitizers a report must not pass for an input error (ASan's default exit status is
# 1): give it its own status, and leave libgmsh's own leaks out. Appended to the options the
# caller set (.ci/sanitizers sends every report to a folder it checks), not replacing them.
if(SOFTGRAIN_SANITIZE)
  set_tests_properties(reliability.setup ${reliability_tests} PROPERTIES ENVIRONMENT_MODIFICATION
    "ASAN_OPTIONS=string_append::exitcode=86;UBSAN_OPTIONS=string_append::print_stacktrace=1;LSAN_OPTIONS=string_append::suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()
