# Hard cases (issue 9): each a short physical experiment that must end finite, without energy
# gain, with nothing through a wall, and in the state theory predicts. In the default test run.
function(stability_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE sandpile_sim GTest::gtest_main ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE SANDPILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS stability ENVIRONMENT OMP_NUM_THREADS=1)
endfunction()

stability_test(test_stiffness)
stability_test(test_material_values)
stability_test(test_frictions)
stability_test(test_contact_onset)
stability_test(test_bad_input)
stability_test(test_run_guard sandpile_analysis)
