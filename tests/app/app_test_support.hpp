#pragma once
// Running the demcal program (or any command) from the app tests and reading what it printed.
#include <array>
#include <cstdio>
#include <string>

#include <sys/wait.h>

namespace demcal::app_test {

struct Result {
  int code;         // exit status
  std::string out;  // what the command printed (see `Streams`)
};

enum class Streams { stdout_only, both };

// `command` through /bin/sh; stderr is dropped or merged into `out`.
inline Result run_shell(const std::string& command, Streams streams = Streams::both) {
  const std::string cmd = command + (streams == Streams::both ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  std::array<char, 4096> buf;
  while (size_t n = fread(buf.data(), 1, buf.size(), pipe)) out.append(buf.data(), n);
  const int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}

// `demcal ARGS`.
inline Result run_demcal(const std::string& args, Streams streams = Streams::both) {
  return run_shell(std::string(DEMCAL_EXE) + " " + args, streams);
}

}  // namespace demcal::app_test
