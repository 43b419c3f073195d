#pragma once
// Which demcal this is: written at build time by cmake/build_info.cmake (build_info.cpp in the build
// folder). `demcal --version` prints it, and the campaign runner stores it with every trial.
namespace demcal::build {

const char* version();     // the project version (CMakeLists.txt), e.g. "0.1.0"
const char* commit();      // git commit, 12 hex digits, "-dirty" with uncommitted changes; "unknown"
const char* build_type();  // CMAKE_BUILD_TYPE
const char* compiler();    // compiler id and version, e.g. "GNU 12.2.0"
const char* flags();       // every flag and option that enters the results key
// 16 hex digits over the sources that make a trial's numbers (kernel, doe, the calibration rooms that
// make and score a trial), the compiler and the flags: two builds with the same key give the same
// results for the same trial. A docs or test commit keeps it.
const char* results_key();
int results_key_files();  // how many source files the key covers

}  // namespace demcal::build
