cmake_minimum_required(VERSION 3.20)
project(demcal VERSION 0.1.0 LANGUAGES CXX)

# Release by default: the kernel is useless at -O0 speed.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DEMCAL_NATIVE "Tune for the build machine's CPU (-march=native)" OFF)
option(DEMCAL_BUILD_TESTS "Build the GoogleTest suites" ON)

add_compile_options(-Wall -Wextra -Wpedantic)
if(DEMCAL_NATIVE)
  add_compile_options(-march=native)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(NLopt REQUIRED)
find_package(Ceres REQUIRED)
# Optional: with MPI, `mpirun -np N demcal run` spreads a campaign's trials over N - 1 worker ranks
# (docs/cluster.md). -DCMAKE_DISABLE_FIND_PACKAGE_MPI=ON builds without it where it is installed.
find_package(MPI COMPONENTS CXX)
if(MPI_CXX_FOUND)
  message(STATUS "demcal: with MPI (the MPI ${MPI_CXX_VERSION} standard)")
else()
  message(STATUS "demcal: without MPI (install libopenmpi-dev openmpi-bin for mpirun -np N demcal run)")
endif()

add_subdirectory(kernel)
add_subdirectory(doe)
add_subdirectory(db)
add_subdirectory(calibration)
add_subdirectory(bench)
add_subdirectory(app)

if(DEMCAL_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
