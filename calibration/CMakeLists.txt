# Studies, targets, the angle-and-ratio criterion, scoring and the campaign runner, in rooms. A room may
# include the rooms before it in this list, never one after it (tests/calibration/test_layout.cpp
# enforces it):
#   study       reading and checking a study; plans, fidelity levels, scene patches, the scene table's
#               calibration view, content hashes, displacement CSV targets
#   scoring     a scene's measurements, the angle-and-ratio criterion, scoring a point against targets
#   optimizers  the optimiser interface and its NLopt and Ceres methods (no store, no DEM)
#   campaign    the campaign runner: store, budget, progress, trial runner, worker pool and work queue,
#               and the plan, screen and optimizer campaigns
#   analysis    `demcal analyze` over a store: parameter sensitivity per measurement, and the speed and
#               error of each fidelity level; a campaign's expected wall time from a store's costs
#               (`demcal validate --workers`)
#   report      the HTML report, its SVG plots and its speed-error section
# One library over all rooms: the order is a rule of the sources, not of the link line.
file(GLOB_RECURSE DEMCAL_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# campaign/mpi_*.cpp: the MPI pool, the only sources that include mpi.h; built only with MPI.
if(NOT MPI_CXX_FOUND)
  list(FILTER DEMCAL_CALIBRATION_SOURCES EXCLUDE REGEX "/mpi_[^/]*\\.cpp$")
endif()
if(DEMCAL_CALIBRATION_SOURCES)
  add_library(demcal_calibration STATIC ${DEMCAL_CALIBRATION_SOURCES})
  target_include_directories(demcal_calibration PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(demcal_calibration PUBLIC demcal_kernel Eigen3::Eigen NLopt::nlopt Ceres::ceres
                        OpenMP::OpenMP_CXX)
  if(MPI_CXX_FOUND)
    # PUBLIC: the program's MPI start (app/mpi_run.cpp) and the tests see the same switch.
    target_link_libraries(demcal_calibration PUBLIC MPI::MPI_CXX)
    target_compile_definitions(demcal_calibration PUBLIC DEMCAL_WITH_MPI)
  endif()
  foreach(lib demcal_doe demcal_db)
    if(TARGET ${lib})
      target_link_libraries(demcal_calibration PUBLIC ${lib})
    endif()
  endforeach()
endif()
