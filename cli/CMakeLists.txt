add_executable(sandpile main.cpp run_command.cpp angle_command.cpp frame_source.cpp history_command.cpp fit_command.cpp arches_command.cpp network_command.cpp viz_commands.cpp figures_command.cpp restitution_command.cpp export_command.cpp)
target_link_libraries(sandpile PRIVATE sandpile_sim sandpile_analysis sandpile_viz CLI11::CLI11 nlohmann_json::nlohmann_json)
# The executable lives at build/sandpile, where the README and scripts call it.
set_target_properties(sandpile PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The figure script is run from the source tree, where users find it to copy and edit.
target_compile_definitions(sandpile PRIVATE SANDPILE_FIGURE_SCRIPT="${PROJECT_SOURCE_DIR}/viz/figures/make_figures.py")
