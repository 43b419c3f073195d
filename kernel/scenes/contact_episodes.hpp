#pragma once
// Records every contact episode of a run (from first touch to separation): the two bodies, start time,
// duration, largest overlap and normal force, and the bodies' velocities at impact and separation.
// For small validation scenes (the custom scene); it walks all contacts every step, so large scenes
// leave it off.
#include <cstdint>
#include <map>
#include <vector>

#include <nlohmann/json.hpp>

#include "kernel/sim/system.hpp"

namespace demcal {

struct ContactEpisode {
  int particle_a = 0;        // input id
  int particle_b = -1;       // input id, or -1 for a wall contact
  int wall = -1;             // wall index, or -1
  double start_time = 0.0;   // [s]
  double end_time = -1.0;    // [s]; < 0 while ongoing
  double max_overlap = 0.0;  // [m]
  double max_normal_force = 0.0;  // [N]
  Vec3 normal = Vec3::Zero();     // last normal, from b (or the wall) towards a
  double impact_normal_velocity = 0.0;      // relative normal velocity at first touch [m/s], < 0 approaching
  double separation_normal_velocity = 0.0;  // relative normal velocity at separation [m/s]
  // Velocity of each particle body at separation, split along and across the last normal.
  double a_normal_velocity = 0.0, a_tangential_velocity = 0.0;
  double b_normal_velocity = 0.0, b_tangential_velocity = 0.0;
};

class ContactEpisodes {
 public:
  explicit ContactEpisodes(std::size_t max_episodes = 100000) : max_episodes_(max_episodes) {}
  // Call after every step (and once before the first).
  void update(const System& s);
  const std::vector<ContactEpisode>& finished() const { return finished_; }
  // Finished episodes then the ongoing ones, as the `contacts` array of the run output.
  nlohmann::json to_json(const System& s) const;
  bool truncated() const { return truncated_; }

 private:
  struct Key {
    std::int64_t a, b;  // b: particle id, or -(wall + 1) * 2^32 - feature for walls
    bool operator<(const Key& o) const { return a != o.a ? a < o.a : b < o.b; }
  };
  void touch(const System& s, const Key& key, int i, int j, int wall, const Vec3& n, double overlap, double fn,
             double v_n_rel);
  void close(const System& s, ContactEpisode& e);

  std::map<Key, ContactEpisode> open_;
  std::map<Key, std::int64_t> seen_at_;
  std::vector<ContactEpisode> finished_;
  std::size_t max_episodes_;
  bool truncated_ = false;
  std::int64_t step_ = -1;
};

}  // namespace demcal
