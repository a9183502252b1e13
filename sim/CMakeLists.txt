# The simulator library. toml++ is private to scene/scene_parser.cpp and HDF5 to io/snapshot_writer.cpp,
# so a change to a contact law recompiles neither.
add_library(sandpile_sim
  observables.cpp
  run_driver.cpp
  simulation.cpp
  io/run_summary.cpp
  io/snapshot_writer.cpp
  physics/contact_history.cpp
  physics/contact_list.cpp
  physics/effects.cpp
  physics/force_computation.cpp
  physics/integrator.cpp
  physics/neighbor_search.cpp
  physics/particles.cpp
  physics/time_step.cpp
  physics/wall.cpp
  scene/discharge_box.cpp
  scene/random_fill.cpp
  scene/scene.cpp
  scene/scene_overrides.cpp
  scene/scene_parser.cpp
)
target_include_directories(sandpile_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sandpile_sim PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
                                   PRIVATE tomlplusplus::tomlplusplus ${HDF5_C_LIBRARIES})
target_include_directories(sandpile_sim PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(sandpile_sim PRIVATE ${HDF5_C_DEFINITIONS})
target_compile_options(sandpile_sim PRIVATE -Wall -Wextra)
