# Studies, targets, the angle-and-ratio criterion, scoring and the campaign runner.
file(GLOB_RECURSE DEMCAL_CALIBRATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(DEMCAL_CALIBRATION_SOURCES)
  add_library(demcal_calibration STATIC ${DEMCAL_CALIBRATION_SOURCES})
  target_include_directories(demcal_calibration PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(demcal_calibration PUBLIC demcal_kernel Eigen3::Eigen NLopt::nlopt Ceres::ceres
                        OpenMP::OpenMP_CXX)
  foreach(lib demcal_doe demcal_db)
    if(TARGET ${lib})
      target_link_libraries(demcal_calibration PUBLIC ${lib})
    endif()
  endforeach()
endif()
