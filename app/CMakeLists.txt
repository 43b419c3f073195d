# The demcal command-line program.

# The build's identity (app/build_info.hpp), regenerated on every build because the git commit changes
# without CMake knowing. FLAGS lists what the results key covers besides the sources: the compiler
# flags of every configuration-dependent kind and the libraries whose headers are compiled in.
string(TOUPPER "${CMAKE_BUILD_TYPE}" demcal_build_type_upper)
get_directory_property(demcal_directory_options COMPILE_OPTIONS)
get_target_property(demcal_kernel_options demcal_kernel COMPILE_OPTIONS)
set(demcal_result_flags
    "CXX_FLAGS=${CMAKE_CXX_FLAGS}${CMAKE_CXX_FLAGS_${demcal_build_type_upper}};"
    "options=${demcal_directory_options};kernel=${demcal_kernel_options};"
    "std=${CMAKE_CXX_STANDARD};native=${DEMCAL_NATIVE};Eigen=${Eigen3_VERSION};OpenMP=${OpenMP_CXX_FLAGS}")
string(REPLACE ";" " " demcal_result_flags "${demcal_result_flags}")
string(REGEX REPLACE "  +" " " demcal_result_flags "${demcal_result_flags}")
set(demcal_build_info_cpp ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_custom_target(demcal_build_info_source
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${demcal_build_info_cpp}
          -DVERSION=${PROJECT_VERSION} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" "-DFLAGS=${demcal_result_flags}"
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${demcal_build_info_cpp}
  COMMENT "demcal build identity (version, commit, results key)"
  VERBATIM)
add_library(demcal_build_info STATIC ${demcal_build_info_cpp})
target_include_directories(demcal_build_info PUBLIC ${PROJECT_SOURCE_DIR})
add_dependencies(demcal_build_info demcal_build_info_source)

file(GLOB DEMCAL_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# mpi_run.cpp: MPI_Init and the ranks' roles; built only with MPI (it comes with demcal_calibration).
if(NOT MPI_CXX_FOUND)
  list(FILTER DEMCAL_APP_SOURCES EXCLUDE REGEX "/mpi_[^/]*\\.cpp$")
endif()
if(DEMCAL_APP_SOURCES)
  add_executable(demcal ${DEMCAL_APP_SOURCES})
  target_link_libraries(demcal PRIVATE demcal_kernel demcal_build_info)
  foreach(lib demcal_bench_lib demcal_doe demcal_db demcal_calibration)
    if(TARGET ${lib})
      target_link_libraries(demcal PRIVATE ${lib})
    endif()
  endforeach()
endif()
