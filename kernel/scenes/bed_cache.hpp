#pragma once
// The one cache of prepared beds, in two layers:
//  - in this process: the few most recent beds by key, so the trials of a campaign that share a bed
//    prepare (or read) it once per process. The lining's prepared beds live only here: they carry
//    velocities and contact history that the file format does not;
//  - on disk, for the 3D beds of prepare_bed: one text file per bed key holding its body records at
//    full precision. Format 2: "demcal-bed 2", "key K", "compaction DONE REACHED LID_DENSITY
//    LID_PRESSURE STEPS", "bodies N", then per body "x y z r shape qw qx qy qz". What the file holds is
//    also kept in this process (by file name, while the file exists), so a reuse skips the read.
// Both layers give back exactly what was stored, so a hit is bit-identical to the run that stored it.
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "kernel/scenes/bed.hpp"

namespace demcal {

// The in-process layer: the `kept` most recently stored values by key (the oldest goes). Thread-safe;
// values are made outside it, so two threads missing one key at once both make theirs and the first
// stored is kept.
template <class T>
class KeptBeds {
 public:
  explicit KeptBeds(std::size_t kept) : kept_(kept) {}

  std::shared_ptr<const T> find(const std::string& key) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = values_.find(key);
    return it == values_.end() ? nullptr : it->second;
  }

  void store(const std::string& key, std::shared_ptr<const T> value) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!values_.emplace(key, std::move(value)).second) return;
    order_.push_back(key);
    if (order_.size() > kept_) {
      values_.erase(order_.front());
      order_.erase(order_.begin());
    }
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const T>> values_;
  std::vector<std::string> order_;  // oldest first
  std::size_t kept_;
};

// False when neither this process nor the file holds the bed (the file missing, of another format or
// key, or truncated).
bool load_bed_cache(const std::string& file, const std::string& key, std::vector<BedBody>& bodies,
                    CompactionResult& compaction);

// Written to a temporary name and renamed, so concurrent trials never read half a file, and kept in
// this process. A folder that cannot be written only costs the reuse.
void store_bed_cache(const std::string& file, const std::string& key, const std::vector<BedBody>& bodies,
                     const CompactionResult& compaction);

}  // namespace demcal
