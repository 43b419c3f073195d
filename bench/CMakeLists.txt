# Kernel benchmarks (used by `demcal bench`). Figures, never assertions: tests do not time anything.
file(GLOB DEMCAL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(DEMCAL_BENCH_SOURCES)
  add_library(demcal_bench_lib STATIC ${DEMCAL_BENCH_SOURCES})
  target_include_directories(demcal_bench_lib PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(demcal_bench_lib PUBLIC demcal_kernel)
endif()
if(TARGET demcal_bench_lib)
  # The surcharge stress case runs the committed seed 002 scene file.
  target_compile_definitions(demcal_bench_lib PRIVATE DEMCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
