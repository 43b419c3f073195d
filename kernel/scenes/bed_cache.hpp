#pragma once
// The on-disk bed cache: one text file per bed key holding its body records at full precision.
// Format 2: "demcal-bed 2", "key K", "compaction DONE REACHED LID_DENSITY LID_PRESSURE STEPS", "bodies N",
// then per body "x y z r shape qw qx qy qz".
#include <string>
#include <vector>

#include "kernel/scenes/bed.hpp"

namespace demcal {

// False when the file is missing, of another format or key, or truncated.
bool load_bed_cache(const std::string& file, const std::string& key, std::vector<BedBody>& bodies,
                    CompactionResult& compaction);

// Written to a temporary name and renamed, so concurrent trials never read half a file. A folder that
// cannot be written only costs the reuse.
void store_bed_cache(const std::string& file, const std::string& key, const std::vector<BedBody>& bodies,
                     const CompactionResult& compaction);

}  // namespace demcal
