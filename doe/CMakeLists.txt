# Designs of experiments: model-combination enumeration, factorials, LHS, Sobol, CCD, Box-Behnken, screening.
file(GLOB_RECURSE DEMCAL_DOE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(DEMCAL_DOE_SOURCES)
  add_library(demcal_doe STATIC ${DEMCAL_DOE_SOURCES})
  target_include_directories(demcal_doe PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(demcal_doe PUBLIC Eigen3::Eigen)
endif()
