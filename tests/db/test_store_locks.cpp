// Opening a store that this process already has open (every stage of a `demcal run` does) keeps the
// first connection's locks. Closing any descriptor of a file drops every POSIX lock the process holds
// on it; had the second open read the file's header through a descriptor of its own, another
// process's connection would take itself for the last one when it closed and delete the
// write-ahead log the first connection still writes to (its later commits lost with the log).
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <string>

#include "db/store.hpp"
#include "test_support.hpp"

namespace demcal::db {
namespace {

using testing::TempDir;

// Whether another process finds bytes [offset, offset + length) of `file` locked (as read or write) by
// this one.
bool another_process_sees_a_lock(const std::string& file, off_t offset, off_t length = 1) {
  const pid_t child = fork();
  if (child == 0) {
    const int fd = open(file.c_str(), O_RDWR);
    if (fd < 0) _exit(2);
    struct flock probe {};
    probe.l_type = F_WRLCK;
    probe.l_whence = SEEK_SET;
    probe.l_start = offset;
    probe.l_len = length;
    if (fcntl(fd, F_GETLK, &probe) != 0) _exit(2);
    _exit(probe.l_type == F_UNLCK ? 0 : 1);
  }
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) != 2) << "could not probe " << file;
  return WIFEXITED(status) && WEXITSTATUS(status) == 1;
}

// What SQLite's unix VFS locks: a connection to a WAL database holds a SHARED lock on the database file
// (a read lock on the 510 bytes after the pending and reserved bytes at 1 GiB) while it is open, which
// is what tells a closing connection elsewhere that it is not the last; and a read lock on the -shm
// file's "dead man switch" byte, after its 8 WAL locks from byte 120.
constexpr off_t kSharedFirst = 0x40000000 + 2, kSharedSize = 510;
constexpr off_t kShmDeadManSwitch = 128;

TEST(StoreLocks, OpeningTheStoreAgainKeepsTheFirstConnectionsLocks) {
  TempDir dir;
  const std::string file = dir.file("store.sqlite");
  const Store first = Store::open(file, OpenMode::create_or_open);
  first.trial_counts();  // a read: the connection maps the -shm file and holds its lock
  ASSERT_TRUE(another_process_sees_a_lock(file, kSharedFirst, kSharedSize));
  ASSERT_TRUE(another_process_sees_a_lock(file + "-shm", kShmDeadManSwitch));
  { const Store second = Store::open(file, OpenMode::read_only); }
  { const Store third = Store::open(file, OpenMode::create_or_open); }
  EXPECT_TRUE(another_process_sees_a_lock(file, kSharedFirst, kSharedSize))
      << "opening the store again dropped the first connection's lock on the database file";
  EXPECT_TRUE(another_process_sees_a_lock(file + "-shm", kShmDeadManSwitch));
}

}  // namespace
}  // namespace demcal::db
