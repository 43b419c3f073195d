// One run at a time per store: a second lock on it is refused, naming who holds it, and a holder that
// dies (kill -9 included) leaves the store free.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <optional>

#include "db/db_error.hpp"
#include "db/run_lock.hpp"
#include "test_support.hpp"

namespace demcal::db {
namespace {

using testing::TempDir;

// The message of taking the lock of `store`, or "" when it was taken (and let go again).
std::string refusal(const std::string& store) {
  try {
    RunLock lock(store);
    return "";
  } catch (const DbError& e) {
    return e.what();
  }
}

TEST(RunLock, ASecondLockOnTheStoreIsRefusedNamingTheFirst) {
  TempDir dir;
  const std::string store = dir.file("results.sqlite");
  {
    RunLock first(store);
    const std::string why = refusal(store);
    EXPECT_NE(why.find(store + ": another demcal run is writing this store (pid " + std::to_string(getpid()) + " on "),
              std::string::npos)
        << why;
    EXPECT_NE(why.find("since "), std::string::npos) << why;
    EXPECT_EQ(refusal(dir.file("other.sqlite")), "");  // another store is another lock
  }
  EXPECT_EQ(refusal(store), "");  // let go with its holder
  EXPECT_TRUE(std::filesystem::exists(RunLock::file_of(store)));
}

TEST(RunLock, AHolderKilledWithSigkillLeavesTheStoreFree) {
  TempDir dir;
  const std::string store = dir.file("results.sqlite");
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t holder = fork();
  if (holder == 0) {
    std::optional<RunLock> lock;
    try {
      lock.emplace(store);
    } catch (...) {
      _exit(1);
    }
    const char byte = 1;
    if (write(ready[1], &byte, 1) != 1) _exit(1);
    for (;;) pause();
  }
  char byte = 0;
  ASSERT_EQ(read(ready[0], &byte, 1), 1);
  const std::string why = refusal(store);
  EXPECT_NE(why.find("(pid " + std::to_string(holder) + " on "), std::string::npos) << why;
  kill(holder, SIGKILL);
  int status = 0;
  waitpid(holder, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(refusal(store), "");
  close(ready[0]);
  close(ready[1]);
}

TEST(RunLock, AStoreInAMissingFolderSaysSo) {
  TempDir dir;
  const std::string store = dir.file("no_such_folder/results.sqlite");
  const std::string why = refusal(store);
  EXPECT_NE(why.find(store + ": cannot create the run lock " + store + "-runlock: No such file or directory"),
            std::string::npos)
      << why;
}

}  // namespace
}  // namespace demcal::db
