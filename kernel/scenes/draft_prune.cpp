#include "kernel/scenes/draft_prune.hpp"

#include <stdexcept>

namespace demcal {

System subset_with_history(const System& s, const std::vector<std::uint8_t>& keep) {
  if (s.clumps.size() > 0) throw std::logic_error("subset_with_history: systems with clumps are not handled");
  const int n = s.particles.size();
  std::vector<int> order, new_of(n, -1);
  for (int i = 0; i < n; ++i)
    if (keep[i]) {
      new_of[i] = int(order.size());
      order.push_back(i);
    }
  const int kept = int(order.size());
  for (int i = 0; i < n; ++i)
    if (!keep[i]) order.push_back(i);
  System out = s;
  out.particles.permute(order);
  out.particles.resize(kept);

  // Pair history in the new numbering: only touching pairs matter (carry_history reads no others).
  const PairList& L = s.pairs;
  PairList P;
  P.stride = L.stride;
  P.offsets.assign(kept + 1, 0);
  if (!L.offsets.empty()) {
    for (int a = 0; a < kept; ++a) {
      const int i = order[a];
      for (int k = L.offsets[i]; k < L.offsets[i + 1]; ++k) {
        const int b = new_of[L.neighbor[k]];
        if (!L.touching[k] || b < 0) continue;
        P.neighbor.push_back(b);
        P.history.insert(P.history.end(), L.history.begin() + size_t(k) * L.stride,
                         L.history.begin() + size_t(k + 1) * L.stride);
        P.touching.push_back(1);
        P.normal_force.push_back(L.normal_force[k]);
        P.overlap.push_back(L.overlap[k]);
      }
      P.offsets[a + 1] = P.pairs();
    }
  }
  out.pairs = std::move(P);

  // Wall slots likewise, by particle.
  for (WallState& w : out.walls) {
    const WallCandidates& old = w.candidates;
    WallCandidates c;
    c.slots = old.slots;
    const int stride = L.stride;
    c.tri_offset.push_back(0);
    const bool csr = old.tri_offset.size() == old.particle.size() + 1;
    for (int q = 0; q < int(old.particle.size()); ++q) {
      const int b = new_of[old.particle[q]];
      if (b < 0) continue;
      c.particle.push_back(b);
      if (csr) {
        c.triangles.insert(c.triangles.end(), old.triangles.begin() + old.tri_offset[q], old.triangles.begin() + old.tri_offset[q + 1]);
        c.tri_offset.push_back(int(c.triangles.size()));
      }
      c.active.push_back(old.active[q]);
      for (int slot = 0; slot < old.slots; ++slot) {
        const size_t from = size_t(q) * old.slots + slot;
        c.feature.push_back(old.feature[from]);
        c.normal.push_back(old.normal[from]);
        c.normal_force.push_back(old.normal_force[from]);
        c.overlap.push_back(old.overlap[from]);
        c.history.insert(c.history.end(), old.history.begin() + from * stride, old.history.begin() + (from + 1) * stride);
      }
    }
    w.candidates = std::move(c);
  }
  out.position_at_build = out.particles.position;
  return out;
}

double rebase_clock(System& s, int moving_wall) {
  WallState& w = s.walls[moving_wall];
  if (w.wall.motion.angular_speed != 0.0) throw std::logic_error("rebase_clock: only translating walls");
  // A delayed or ramped motion would need its start time moved too, and cannot be moved mid-ramp.
  if (w.wall.motion.start_time != 0.0 || w.wall.motion.ramp_time != 0.0)
    throw std::logic_error("rebase_clock: only motions at full speed from t = 0");
  const Vec3 shift = w.wall.motion.velocity * s.time;
  auto mesh = std::make_shared<geometry::TriangleMesh>(*w.wall.mesh);
  for (Vec3& v : mesh->vertices) v += shift;
  mesh->bbox_min += shift;
  mesh->bbox_max += shift;
  w.wall.grid = std::make_shared<geometry::TriangleGrid>(*mesh);
  w.wall.mesh = std::move(mesh);
  w.wall.motion.pivot += shift;
  const double removed = s.time;
  s.time = 0.0;
  return removed;
}

}  // namespace demcal
