#include "db/run_lock.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

#include "db/db_error.hpp"

namespace demcal::db {

namespace {

// Who holds the lock, as the lock file says: "pid 123 on host, since 2026-12-25 13:37:20 UTC".
std::string holder_of(int fd) {
  char text[512] = {};
  const ssize_t got = pread(fd, text, sizeof text - 1, 0);
  std::string holder = got > 0 ? std::string(text, std::size_t(got)) : std::string();
  while (!holder.empty() && (holder.back() == '\n' || holder.back() == '\0')) holder.pop_back();
  return holder.empty() ? "a process that has not yet said who it is" : holder;
}

std::string this_process() {
  char host[256] = "host";
  gethostname(host, sizeof host - 1);
  const std::time_t now = std::time(nullptr);
  char when[32] = {};
  std::tm utc{};
  gmtime_r(&now, &utc);
  std::strftime(when, sizeof when, "%Y-%m-%d %H:%M:%S UTC", &utc);
  return "pid " + std::to_string(getpid()) + " on " + host + ", since " + when + "\n";
}

}  // namespace

std::string RunLock::file_of(const std::string& store_path) { return store_path + "-runlock"; }

RunLock::RunLock(const std::string& store_path) {
  const std::string file = file_of(store_path);
  fd_ = open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd_ < 0)
    throw DbError(store_path, "cannot create the run lock " + file + ": " + std::strerror(errno));
  if (flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    const int error = errno;
    const std::string holder = error == EWOULDBLOCK ? holder_of(fd_) : std::string();
    close(fd_);
    fd_ = -1;
    if (error != EWOULDBLOCK)
      throw DbError(store_path, "cannot take the run lock " + file + ": " + std::strerror(error));
    throw DbError(store_path, "another demcal run is writing this store (" + holder +
                                  "); let it end, or stop it first: Ctrl-C, or kill with its pid, makes it finish and store the trials it is "
                                  "running, then end; a second signal ends it at once, leaving them to the next run");
  }
  // Ours now: say who holds it, for the message a second run prints.
  const std::string me = this_process();
  if (ftruncate(fd_, 0) != 0 || pwrite(fd_, me.data(), me.size(), 0) != ssize_t(me.size())) {
    // The lock holds without the note; a second run then says it cannot tell who holds it.
  }
}

RunLock::~RunLock() {
  if (fd_ >= 0) close(fd_);  // lets the lock go; the file stays, for the next run to lock
}

}  // namespace demcal::db
