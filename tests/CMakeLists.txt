# One GoogleTest executable per library folder, mirroring the layout (tests/kernel, tests/doe, ...).
include(GoogleTest)

# demcal_test_suite(FOLDER [RECURSE] LIBS...): the tests in tests/FOLDER linked to LIBS; RECURSE takes
# the sub-folders too (tests/kernel/contact, ... mirror kernel/contact, ...: still one executable).
# Test sources include shared test headers by their path from the repository root.
function(demcal_test_suite folder)
  cmake_parse_arguments(PARSE_ARGV 1 suite "RECURSE" "" "")
  if(suite_RECURSE)
    file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  else()
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  endif()
  if(NOT sources)
    return()
  endif()
  set(name demcal_${folder}_tests)
  # support/temp_cleanup.cpp: removes the process's scratch files under the temp dir at exit.
  add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/support/temp_cleanup.cpp)
  target_link_libraries(${name} PRIVATE ${suite_UNPARSED_ARGUMENTS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    DEMCAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DEMCAL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
endfunction()

demcal_test_suite(kernel RECURSE demcal_kernel demcal_hard_cases)
if(TARGET demcal_doe)
  demcal_test_suite(doe demcal_doe)
endif()
if(TARGET demcal_db)
  demcal_test_suite(db demcal_db)
endif()
if(TARGET demcal_calibration)
  demcal_test_suite(calibration demcal_calibration)
endif()
# End-to-end tests drive the demcal program itself (bad input, determinism, kill-and-resume).
if(TARGET demcal)
  # calibration: the studies test checks every scene file under studies/scenes/ as a campaign does.
  demcal_test_suite(app demcal_kernel demcal_calibration)
  if(TARGET demcal_app_tests)
    add_dependencies(demcal_app_tests demcal)
    target_compile_definitions(demcal_app_tests PRIVATE DEMCAL_EXE="$<TARGET_FILE:demcal>")
    # Which launcher started a process, and the refusals that follow: tested in every build, MPI or not.
    # And how validate writes a duration.
    target_sources(demcal_app_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/parallel_launch.cpp
                   ${PROJECT_SOURCE_DIR}/app/plan_output.cpp)
  endif()
endif()
