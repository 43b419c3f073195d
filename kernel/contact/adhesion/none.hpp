#pragma once
// No adhesion: contact forces act only while the surfaces overlap.
#include <string_view>

#include "kernel/contact/contact_geometry.hpp"
#include "kernel/materials/material.hpp"

namespace demcal::contact::adhesion {

struct None {
  static constexpr std::string_view kName = "none";
  static constexpr int kHistory = 0;
  static constexpr double kRangeFactor = 0.0;  // acts only in contact
  struct Params {};
  static Params resolve(const PairProperties&) { return {}; }
};

}  // namespace demcal::contact::adhesion
