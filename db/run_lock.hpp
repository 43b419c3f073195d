#pragma once
// One campaign at a time writes a store. A second `demcal run` on a store that a live run is writing
// would take that run's trials for its own (a start hands trials left running back to the queue, for
// a run that was killed) and run them twice beside it. The run lock tells the two cases apart: it is
// an flock on a file beside the store, `<store>-runlock`, which the kernel lets go when its process
// ends, however it ends (a kill -9 included), so a killed run never leaves a stale lock behind.
#include <string>

namespace demcal::db {

class RunLock {
 public:
  // Takes the lock of the store at `store_path`, or throws DbError naming the store and the run that
  // holds it (process id, host, since when). Readers (rank, report, validate) need no lock.
  explicit RunLock(const std::string& store_path);
  ~RunLock();
  RunLock(const RunLock&) = delete;
  RunLock& operator=(const RunLock&) = delete;

  // The lock file of the store at `store_path`.
  static std::string file_of(const std::string& store_path);

 private:
  int fd_ = -1;
};

}  // namespace demcal::db
