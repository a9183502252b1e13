# The analysis library: readers into Frame, heap profile and repose angle (GSL fits).
add_library(sandpile_analysis
  contact_dump_reader.cpp
  dump_reader.cpp
  force_network.cpp
  heap_forces.cpp
  repose_angle.cpp
  scene_plate.cpp
  run_file_reader.cpp
  surface_profile.cpp
  thickness_fit.cpp
  wall_arches.cpp
)
target_include_directories(sandpile_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sandpile_analysis PUBLIC sandpile_sim PRIVATE GSL::gsl ${HDF5_C_LIBRARIES})
target_include_directories(sandpile_analysis PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_options(sandpile_analysis PRIVATE -Wall -Wextra)
