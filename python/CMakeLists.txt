# The `sandpile` Python module (pybind11): python/sandpile/ is the package, _sandpile the C++ core
# it wraps. The build tree holds a working package in build/python/sandpile (PYTHONPATH=build/python);
# `cmake --install` puts it in the site-packages of the python3 on PATH (install_package.cmake).
pybind11_add_module(_sandpile module.cpp bind_frame.cpp bind_analysis.cpp bind_run.cpp bind_sweep.cpp)
target_link_libraries(_sandpile PRIVATE sandpile_frontend sandpile_sweep sandpile_sim sandpile_analysis
                      nlohmann_json::nlohmann_json)
target_include_directories(_sandpile PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(_sandpile PRIVATE -Wall -Wextra)
set(package_dir ${PROJECT_BINARY_DIR}/python/sandpile)
set_target_properties(_sandpile PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sandpile/*.py)
foreach(file IN LISTS package_files)
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${package_dir}/${name} COPYONLY)
endforeach()

# Installed by python/install_package.cmake: into the python3 on PATH at install time, or here.
set(SANDPILE_PYTHON_SITE "" CACHE PATH "where cmake --install puts the sandpile package (empty: the python3 on PATH)")
string(REPLACE ";" " " files "${package_files}")
install(CODE "set(SANDPILE_MODULE \"$<TARGET_FILE:_sandpile>\")
set(SANDPILE_PACKAGE_FILES ${files})
set(SANDPILE_SITE \"${SANDPILE_PYTHON_SITE}\")" COMPONENT python)
install(SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/install_package.cmake COMPONENT python)
message(STATUS "sandpile Python module: for ${Python_EXECUTABLE}")
