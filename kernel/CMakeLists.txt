# The DEM engine. Depends on Eigen and OpenMP only: nothing here knows of studies, databases or optimisers.
file(GLOB_RECURSE DEMCAL_KERNEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(NOT DEMCAL_KERNEL_SOURCES)
  message(FATAL_ERROR "kernel/ has no sources")
endif()
add_library(demcal_kernel STATIC ${DEMCAL_KERNEL_SOURCES})
target_include_directories(demcal_kernel PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(demcal_kernel PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
# sqrt() may not set errno: otherwise every sqrt in the contact loop carries a compare and a branch to
# the library call for negative arguments (and cannot be vectorised). The kernel never reads errno;
# results are unchanged (sqrtsd is the same correctly rounded instruction either way).
target_compile_options(demcal_kernel PRIVATE -fno-math-errno)
# The contact laws run over a batch of contacts in one vectorised loop, compiled for several vector
# widths (target_clones in contact/contact_loop.hpp):
#  -fno-trapping-math lets GCC turn the laws' selects (a ? b : c) into vector blends, computing both
#   sides; nothing in the kernel reads floating-point exception flags, and no result changes.
#  -ffp-contract=off keeps a * b + c two roundings in every clone: without it the AVX2 clone fuses
#   them into FMAs and a run would give different numbers on different CPUs.
target_compile_options(demcal_kernel PRIVATE -fno-trapping-math -ffp-contract=off)
