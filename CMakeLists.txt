cmake_minimum_required(VERSION 3.20)
# C is enabled because Debian's HDF5 (and later VTK) CMake modules probe with a C compiler.
project(sandpile VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# -O3 without -ffast-math: the contact laws rely on IEEE behaviour (NaN checks, exact zeros).
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

# Before any find_package: CGAL's package config declares option(BUILD_TESTING ... OFF), which
# would otherwise switch the test suite off in a fresh build directory.
include(CTest)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(GSL REQUIRED)
find_package(ZLIB REQUIRED)  # .gz dumps
find_package(CGAL REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel IOXML IOImage RenderingCore
             RenderingOpenGL2 RenderingFreeType RenderingAnnotation FiltersSources FiltersCore
             InteractionStyle)

add_subdirectory(sim)
add_subdirectory(analysis)
add_subdirectory(viz)
add_subdirectory(cli)

if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()

find_package(benchmark QUIET)
add_subdirectory(bench)
