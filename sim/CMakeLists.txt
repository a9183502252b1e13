# The simulator library. toml++ is private to the scene readers (scene/scene_parser.cpp, scene/wall_reader.cpp, ...) and HDF5 to io/snapshot_writer.cpp and io/checkpoint.cpp,
# so a change to a contact law recompiles neither. GSL gives scene/size_distribution.cpp the normal CDF and its inverse.
add_library(sandpile_sim
  observables.cpp
  run_cadence.cpp
  run_driver.cpp
  insertion.cpp
  run_guard.cpp
  simulation.cpp
  simulation_state.cpp
  io/checkpoint.cpp
  io/output_directory.cpp
  io/run_summary.cpp
  io/snapshot_writer.cpp
  physics/contact/restitution.cpp
  physics/contact_history.cpp
  physics/contact_kernels_stored.cpp
  physics/contact_kernels_summed.cpp
  physics/contact_list.cpp
  physics/effects.cpp
  physics/force_computation.cpp
  physics/integrator.cpp
  physics/neighbor_search.cpp
  physics/particles.cpp
  physics/resident_team.cpp
  physics/rolling_springs.cpp
  physics/time_step.cpp
  physics/wall.cpp
  scene/discharge_box.cpp
  scene/insertion.cpp
  scene/insertion_reader.cpp
  scene/lifted_cylinder.cpp
  scene/poured_cone.cpp
  scene/rotating_drum.cpp
  scene/random_fill.cpp
  scene/scene.cpp
  scene/scene_overrides.cpp
  scene/scene_parser.cpp
  scene/size_distribution.cpp
  scene/wall_reader.cpp
  scene/scene_limits.cpp
  scene/initial_geometry.cpp
)
target_include_directories(sandpile_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sandpile_sim PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
                                   PRIVATE tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json GSL::gsl ${HDF5_C_LIBRARIES})
target_include_directories(sandpile_sim PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(sandpile_sim PRIVATE ${HDF5_C_DEFINITIONS})
# -fno-math-errno (sqrt sets no errno) and -fno-trapping-math (nothing reads FP exception flags)
# let the batched contact loop vectorise; neither changes a result.
target_compile_options(sandpile_sim PRIVATE -Wall -Wextra -fno-math-errno -fno-trapping-math)
