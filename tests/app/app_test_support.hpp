#pragma once
// Running the demcal program (or any command) from the app tests and reading what it printed.
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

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

// Starts `words` (the first looked up on PATH) in the background with stderr into `log` and stdout
// discarded, for tests that watch a run's progress or kill it; returns the child's pid.
inline pid_t start_logged(std::vector<std::string> words, const std::string& log) {
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 2);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

}  // namespace demcal::app_test
