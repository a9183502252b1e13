# The analysis library: readers into Frame, heap profile and repose angle (GSL fits), force
# network, arches, thickness law. CGAL stays inside alpha_surface.cpp, zlib inside line_source.cpp.
add_library(sandpile_analysis
  alpha_surface.cpp
  contact_dump_reader.cpp
  deck_geometry.cpp
  dump_reader.cpp
  force_network.cpp
  heap_forces.cpp
  lammps_deck.cpp
  lammps_data_file.cpp
  liggghts_deck.cpp
  liggghts_writer.cpp
  line_source.cpp
  particle_import.cpp
  repose_angle.cpp
  scene_plate.cpp
  run_file_reader.cpp
  surface_profile.cpp
  tail_criteria.cpp
  thickness_fit.cpp
  wall_arches.cpp
)
target_include_directories(sandpile_analysis PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sandpile_analysis PUBLIC sandpile_sim PRIVATE GSL::gsl CGAL::CGAL ZLIB::ZLIB ${HDF5_C_LIBRARIES})
target_include_directories(sandpile_analysis PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_options(sandpile_analysis PRIVATE -Wall -Wextra)
