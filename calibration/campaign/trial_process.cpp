#include "calibration/campaign/trial_process.hpp"

#include <omp.h>
#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <exception>
#include <vector>

#include "calibration/campaign/trial_wire.hpp"

namespace demcal::calibration {

namespace {

std::string read_all(int fd) {
  std::string out;
  char buf[65536];
  for (;;) {
    const ssize_t n = read(fd, buf, sizeof buf);
    if (n > 0) out.append(buf, std::size_t(n));
    else if (n == 0 || errno != EINTR) break;
  }
  return out;
}

// False when the reader went away (it died): the caller learns why from waitpid.
bool write_all(int fd, const std::string& text, bool socket) {
  std::size_t done = 0;
  while (done < text.size()) {
    // On the socket, MSG_NOSIGNAL: a child that died must not take its parent down with SIGPIPE.
    const ssize_t n = socket ? send(fd, text.data() + done, text.size() - done, MSG_NOSIGNAL)
                             : write(fd, text.data() + done, text.size() - done);
    if (n > 0) done += std::size_t(n);
    else if (n < 0 && errno != EINTR) return false;
  }
  return true;
}

std::string death_of(int status, const std::string& output) {
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  std::string why = "exited with status " + std::to_string(WEXITSTATUS(status));
  try {
    const nlohmann::json j = nlohmann::json::parse(output);
    if (j.is_object() && j.contains("error")) why += ": " + j["error"].get<std::string>();
  } catch (const std::exception&) {
  }
  return why;
}

}  // namespace

ProcessRun run_trial_process(const std::string& exe, const std::string& request_json, const std::string& label) {
  // stdin: a socket, so that writing to a child that died early fails instead of raising SIGPIPE.
  int in[2], out[2];
  if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, in) != 0)
    return {std::nullopt, std::string("could not start its process: socketpair: ") + std::strerror(errno)};
  if (pipe2(out, O_CLOEXEC) != 0) {
    close(in[0]);
    close(in[1]);
    return {std::nullopt, std::string("could not start its process: pipe: ") + std::strerror(errno)};
  }
  // Built before fork: the child may only make async-signal-safe calls until exec.
  std::vector<std::string> words = {exe, "trial", "--trial", label};
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  const pid_t parent = getpid();
  const pid_t pid = fork();
  if (pid == 0) {
    // A trial does not outlive the worker that runs it: when its rank dies (and the launcher ends
    // the job), the trial is killed too instead of running on for hours with nobody to read it.
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);
    dup2(in[1], 0);
    dup2(out[1], 1);
    // Nothing else of the parent's (its MPI connections among them) reaches the trial.
    close_range(3, ~0U, 0);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  close(in[1]);
  close(out[1]);
  if (pid < 0) {
    close(in[0]);
    close(out[0]);
    return {std::nullopt, std::string("could not start its process: fork: ") + std::strerror(errno)};
  }
  // The child reads its whole request before it writes anything, so writing it all first cannot block both.
  write_all(in[0], request_json, true);
  shutdown(in[0], SHUT_WR);
  const std::string output = read_all(out[0]);
  close(in[0]);
  close(out[0]);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    try {
      return {outcome_from_json(nlohmann::json::parse(output)), {}};
    } catch (const std::exception& e) {
      return {std::nullopt, std::string("exited without an outcome: ") + e.what()};
    }
  }
  return {std::nullopt, death_of(status, output)};
}

TrialOutcome died_every_time(const std::string& first_death, const std::string& last_death) {
  TrialOutcome out;
  out.status = db::TrialStatus::failed;
  out.reason = "its process died in each of " + std::to_string(kTrialProcessRuns) + " runs: " + first_death +
               (last_death == first_death ? ", both times" : "; then " + last_death);
  return out;
}

int serve_one_trial(int in_fd, int out_fd) {
  TrialRequest request;
  try {
    request = request_from_json(nlohmann::json::parse(read_all(in_fd)));
  } catch (const std::exception& e) {
    write_all(out_fd, nlohmann::json({{"error", e.what()}}).dump(), false);
    return 2;
  }
  omp_set_num_threads(request.threads);
  // run_trial_request turns what a scene throws into a failed trial: a death is a real one.
  return write_all(out_fd, outcome_to_json(run_trial_request(request)).dump(), false) ? 0 : 1;
}

}  // namespace demcal::calibration
