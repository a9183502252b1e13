# `cmake --install` of the python component: the package goes into the site-packages of the
# python3 on PATH at install time (an active venv's), or into SANDPILE_PYTHON_SITE when the build
# was configured with one. A python3 whose extension suffix differs from the module's (another
# Python version) is refused: the module would not import there.
# Set by python/CMakeLists.txt before this runs: SANDPILE_MODULE, SANDPILE_PACKAGE_FILES, SANDPILE_SITE.
set(site "${SANDPILE_SITE}")
if(NOT site)
  find_program(python python3 REQUIRED NO_CACHE)
  execute_process(COMMAND ${python} -c
                  "import sysconfig; print(sysconfig.get_path('platlib')); print(sysconfig.get_config_var('EXT_SUFFIX'))"
                  OUTPUT_VARIABLE answer OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed)
  if(failed)
    message(FATAL_ERROR "sandpile: ${python} could not say where its packages go")
  endif()
  string(REPLACE "\n" ";" answer "${answer}")
  list(GET answer 0 site)
  list(GET answer 1 suffix)
  get_filename_component(module_name "${SANDPILE_MODULE}" NAME)
  if(NOT module_name STREQUAL "_sandpile${suffix}")
    message(FATAL_ERROR "sandpile: the module was built as ${module_name}, but ${python} loads _sandpile${suffix}: "
                        "configure the build for it (cmake -S . -B build -DPython_EXECUTABLE=${python}) and build again")
  endif()
  message(STATUS "sandpile: installing the Python package for ${python}")
endif()
file(INSTALL ${SANDPILE_MODULE} ${SANDPILE_PACKAGE_FILES} DESTINATION "${site}/sandpile")
