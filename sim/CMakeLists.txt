# The simulator library. toml++ is private to scene_parser.cpp and HDF5 to snapshot_writer.cpp,
# so a change to a contact law recompiles neither.
add_library(sandpile_sim
  contact_history.cpp
  contact_list.cpp
  discharge_box.cpp
  effects.cpp
  force_computation.cpp
  integrator.cpp
  neighbor_search.cpp
  observables.cpp
  particles.cpp
  random_fill.cpp
  run_driver.cpp
  run_summary.cpp
  scene.cpp
  scene_parser.cpp
  simulation.cpp
  snapshot_writer.cpp
  time_step.cpp
  wall.cpp
)
target_include_directories(sandpile_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sandpile_sim PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX
                                   PRIVATE tomlplusplus::tomlplusplus ${HDF5_C_LIBRARIES})
target_include_directories(sandpile_sim PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(sandpile_sim PRIVATE ${HDF5_C_DEFINITIONS})
target_compile_options(sandpile_sim PRIVATE -Wall -Wextra)
