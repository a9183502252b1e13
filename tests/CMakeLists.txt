# One executable per test family; each registers its cases with CTest via gtest_discover_tests.
include(GoogleTest)

# sandpile_test(NAME [SERIAL]): SERIAL tests choose their own thread counts and run alone.
function(sandpile_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE sandpile_sim GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE SANDPILE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if("SERIAL" IN_LIST ARGN)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit RUN_SERIAL TRUE)
  else()
    # One thread each: ctest runs two tests at once on two cores.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1)
  endif()
endfunction()

sandpile_test(test_contact_law)
sandpile_test(test_normal_impact)
sandpile_test(test_rolling)
sandpile_test(test_tangential_history)
sandpile_test(test_energy)
sandpile_test(test_walls)
sandpile_test(test_scene_parser)
sandpile_test(test_time_step)
sandpile_test(test_determinism SERIAL)
sandpile_test(test_snapshot)
sandpile_test(test_repose_angle)
target_link_libraries(test_repose_angle PRIVATE sandpile_analysis)
sandpile_test(test_readers)
sandpile_test(test_heap_forces)
target_link_libraries(test_heap_forces PRIVATE sandpile_analysis)
sandpile_test(test_contact_dumps)
target_link_libraries(test_contact_dumps PRIVATE sandpile_analysis)
sandpile_test(test_wall_arches)
target_link_libraries(test_wall_arches PRIVATE sandpile_analysis)
sandpile_test(test_thickness_fit)
target_link_libraries(test_thickness_fit PRIVATE sandpile_analysis)
sandpile_test(test_viz SERIAL)  # starts its own Xvfb; alone, so two tests never race for a display
target_link_libraries(test_viz PRIVATE sandpile_viz ${VTK_LIBRARIES})
target_link_libraries(test_readers PRIVATE sandpile_analysis)
target_link_libraries(test_snapshot PRIVATE ${HDF5_C_LIBRARIES})
target_include_directories(test_snapshot PRIVATE ${HDF5_C_INCLUDE_DIRS})

# The reference scene at CI size, run through the command line as a user would.
add_test(NAME reference_scene_ci_size
         COMMAND ${CMAKE_COMMAND} -DSANDPILE=$<TARGET_FILE:sandpile>
                 -DSCENE=${PROJECT_SOURCE_DIR}/data/scenes/zhou2001_ci.toml
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/reference_ci
                 -DBAND=${PROJECT_SOURCE_DIR}/data/reference_ci/band.csv
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/reference_scene_check.cmake)
set_tests_properties(reference_scene_ci_size PROPERTIES LABELS integration TIMEOUT 900 RUN_SERIAL TRUE
                     FIXTURES_SETUP reference_ci_run)

# Every figure regenerated from that run.
add_test(NAME figures_of_a_run
         COMMAND ${CMAKE_COMMAND} -DSANDPILE=$<TARGET_FILE:sandpile> -DRUN=${CMAKE_CURRENT_BINARY_DIR}/reference_ci
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/reference_ci_figures
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/figures_check.cmake)
set_tests_properties(figures_of_a_run PROPERTIES LABELS integration TIMEOUT 300 RUN_SERIAL TRUE
                     FIXTURES_REQUIRED reference_ci_run)

# The analysis commands on LIGGGHTS's own output (tests/data/liggghts): they run, and see its 69 spheres.
set(LIGGGHTS_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data/liggghts)
add_test(NAME history_of_liggghts_dumps
         COMMAND sandpile history ${LIGGGHTS_DATA}/dump40000.liggghts --contacts ${LIGGGHTS_DATA}/contacts40000.local
                 --liggghts-contacts pos,id,force_normal,force_tangential --plate -0.03 0.03 -0.001
                 --density 2500 --rolling-friction 5e-5)
set_tests_properties(history_of_liggghts_dumps PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "\n0,40000,69,")
add_test(NAME vtk_of_liggghts_dumps
         COMMAND sandpile vtk ${LIGGGHTS_DATA}/dump40000.liggghts --contacts ${LIGGGHTS_DATA}/contacts40000.local
                 --liggghts-contacts pos,id,force_normal,force_tangential --out ${CMAKE_CURRENT_BINARY_DIR}/liggghts_vtk)
set_tests_properties(vtk_of_liggghts_dumps PROPERTIES LABELS integration PASS_REGULAR_EXPRESSION "wrote 1 frames")

# Each force term against its closed form, through the function the contact loop calls.
sandpile_test(test_force_terms)

# Broken inputs, one row each in bad_input/cases.tsv: each must be refused with a located message,
# a non-zero exit, no signal and no hang. Debian's python3 (h5py damages run.h5 files).
find_program(DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
add_test(NAME bad_inputs_are_refused
         COMMAND ${DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/run_cases.py $<TARGET_FILE:sandpile>
                 ${CMAKE_CURRENT_BINARY_DIR}/bad_input)
set_tests_properties(bad_inputs_are_refused PROPERTIES LABELS integration TIMEOUT 900)
