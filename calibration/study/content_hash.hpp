#pragma once
// Content hashes that identify studies, design points and trials in the results store. A hash is
// taken over nlohmann's compact dump, which writes object keys in sorted order, so two JSON values
// that mean the same thing hash the same however their keys were written.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace demcal::calibration {

// 128 bits as 32 lowercase hex digits: two independent 64-bit FNV-1a streams, each finished with
// the SplitMix64 mixer. Not cryptographic; collisions between a campaign's few thousand rows are
// what it must rule out, and 128 bits do that with a wide margin.
std::string content_hash(const nlohmann::json& value);

// A non-negative 63-bit seed (SQLite's INTEGER is signed) derived from a content hash.
std::int64_t seed_from_hash(const std::string& hash);

}  // namespace demcal::calibration
