# Visualisation: VTK files and off-screen rendering. VTK headers stay in these files only.
add_library(sandpile_viz field_files.cpp renderer.cpp virtual_display.cpp vtk_files.cpp wall_polygons.cpp)
target_include_directories(sandpile_viz PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sandpile_viz PUBLIC sandpile_analysis PRIVATE ${VTK_LIBRARIES})
target_compile_options(sandpile_viz PRIVATE -Wall -Wextra)
# Registers VTK's OpenGL implementations of the rendering classes (object factories).
vtk_module_autoinit(TARGETS sandpile_viz MODULES ${VTK_LIBRARIES})
