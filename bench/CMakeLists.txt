# The hard cases' builders (hard_cases/), one library for two sizes: the stress suite below runs them
# at full size, the kernel tests (tests/kernel/sim/test_hard_cases.cpp) at test size.
file(GLOB DEMCAL_HARD_CASE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/hard_cases/*.cpp)
add_library(demcal_hard_cases STATIC ${DEMCAL_HARD_CASE_SOURCES})
target_include_directories(demcal_hard_cases PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(demcal_hard_cases PUBLIC demcal_kernel)
# Kernel benchmarks (used by `demcal bench`). Figures, never assertions: tests do not time anything.
file(GLOB DEMCAL_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(DEMCAL_BENCH_SOURCES)
  add_library(demcal_bench_lib STATIC ${DEMCAL_BENCH_SOURCES})
  target_include_directories(demcal_bench_lib PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(demcal_bench_lib PUBLIC demcal_kernel demcal_hard_cases)
endif()
if(TARGET demcal_bench_lib)
  # The surcharge stress case runs the committed seed 002 scene file.
  target_compile_definitions(demcal_bench_lib PRIVATE DEMCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()
