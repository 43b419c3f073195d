#pragma once
// The memory budget of a scene's particles, checked before a bed is inserted: a bed sized by its fill
// height from a tiny radius (or a huge height) would otherwise allocate without bound, or for an hour,
// before its first step. The estimate per sphere covers the particle arrays (about 250 bytes), its
// share of the pair list with contact history (about 8 pairs of up to 100 bytes) and of the cell grid,
// rounded up to kBytesPerSphere. SI units; bytes.
#include <cstdint>
#include <string>

namespace demcal {

inline constexpr double kBytesPerSphere = 2048.0;
inline constexpr double kMemoryBudgetBytes = 8.0 * 1024 * 1024 * 1024;  // 8 GiB: about 4.2 million spheres

// `spheres` as a count, when spheres x kBytesPerSphere fits the budget. Otherwise throws InputError
// naming `file` and `json_path` with the count and the estimate (and for a non-finite or absurd count).
std::int64_t spheres_within_budget(double spheres, const std::string& file, const std::string& json_path);

}  // namespace demcal
