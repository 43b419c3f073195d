#include "calibration/study/content_hash.hpp"

#include <cstdio>

#include "doe/random.hpp"

namespace demcal::calibration {

namespace {

std::uint64_t fnv1a(const std::string& text, std::uint64_t basis) {
  std::uint64_t h = basis;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001B3ULL;
  }
  return doe::detail::mix64(h);
}

}  // namespace

std::string content_hash(const nlohmann::json& value) {
  const std::string text = value.dump();
  const std::uint64_t a = fnv1a(text, 0xCBF29CE484222325ULL);
  const std::uint64_t b = fnv1a(text, 0x84222325CBF29CE4ULL);
  char out[33];
  std::snprintf(out, sizeof out, "%016llx%016llx", static_cast<unsigned long long>(a),
                static_cast<unsigned long long>(b));
  return out;
}

std::int64_t seed_from_hash(const std::string& hash) {
  const std::uint64_t v = std::stoull(hash.substr(0, 16), nullptr, 16);
  return static_cast<std::int64_t>(v >> 1);
}

}  // namespace demcal::calibration
