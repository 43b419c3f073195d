#include "kernel/scenes/contact_episodes.hpp"

namespace demcal {

namespace {
// Index of each input id in the (re-sorted) particle arrays.
std::vector<int> index_by_id(const ParticleStore& P) {
  std::vector<int> out(P.size(), -1);
  for (int k = 0; k < P.size(); ++k) out[P.id[k]] = k;
  return out;
}
}  // namespace

void ContactEpisodes::touch(const System& s, const Key& key, int i, int j, int wall, const Vec3& n, double overlap,
                            double fn, double v_n_rel) {
  const ParticleStore& P = s.particles;
  auto it = open_.find(key);
  if (it == open_.end()) {
    ContactEpisode e;
    e.particle_a = P.id[i];
    e.particle_b = j >= 0 ? P.id[j] : -1;
    e.wall = wall;
    e.start_time = s.time;
    e.impact_normal_velocity = v_n_rel;
    it = open_.emplace(key, e).first;
  }
  ContactEpisode& e = it->second;
  e.max_overlap = std::max(e.max_overlap, overlap);
  e.max_normal_force = std::max(e.max_normal_force, fn);
  e.normal = n;
  seen_at_[key] = step_;
}

void ContactEpisodes::close(const System& s, ContactEpisode& e) {
  const ParticleStore& P = s.particles;
  const std::vector<int> index = index_by_id(P);
  const int i = index[e.particle_a];
  const Vec3 v_a = P.velocity.col(i);
  Vec3 v_b = Vec3::Zero();
  if (e.particle_b >= 0) v_b = P.velocity.col(index[e.particle_b]);
  else if (e.wall >= 0) v_b = s.walls[e.wall].wall.velocity_at(s.walls[e.wall].pose, P.position.col(i));
  e.end_time = s.time;
  e.separation_normal_velocity = (v_a - v_b).dot(e.normal);
  e.a_normal_velocity = v_a.dot(e.normal);
  e.a_tangential_velocity = (v_a - e.a_normal_velocity * e.normal).norm();
  if (e.particle_b >= 0) {
    e.b_normal_velocity = v_b.dot(e.normal);
    e.b_tangential_velocity = (v_b - e.b_normal_velocity * e.normal).norm();
  }
  if (finished_.size() < max_episodes_) finished_.push_back(e);
  else truncated_ = true;
}

void ContactEpisodes::update(const System& s) {
  ++step_;
  const ParticleStore& P = s.particles;
  const PairList& L = s.pairs;
  for (int i = 0; i < P.size(); ++i)
    for (int k = L.offsets[i]; k < L.offsets[i + 1]; ++k) {
      if (!L.touching[k]) continue;
      const int j = L.neighbor[k];
      int a = i, b = j;
      if (P.id[a] > P.id[b]) std::swap(a, b);  // episodes are keyed and reported by input id
      const Vec3 n = (P.position.col(a) - P.position.col(b)).normalized();
      const double v_n = (P.velocity.col(a) - P.velocity.col(b)).dot(n);
      touch(s, {P.id[a], P.id[b]}, a, b, -1, n, L.overlap[k], L.normal_force[k], v_n);
    }
  for (int w = 0; w < static_cast<int>(s.walls.size()); ++w) {
    const WallState& ws = s.walls[w];
    const WallCandidates& C = ws.candidates;
    for (int c = 0; c < static_cast<int>(C.particle.size()); ++c)
      for (int q = 0; q < C.active[c]; ++q) {
        const int i = C.particle[c];
        const size_t slot = size_t(c) * C.slots + q;
        const Vec3& n = C.normal[slot];
        const Vec3 v_wall = ws.wall.velocity_at(ws.pose, P.position.col(i));
        const double v_n = (Vec3(P.velocity.col(i)) - v_wall).dot(n);
        // One episode per particle and wall: a sphere sliding across mesh facets stays one contact.
        touch(s, {P.id[i], -std::int64_t(w + 1)}, i, -1, w, n, C.overlap[slot], C.normal_force[slot], v_n);
      }
  }
  for (auto it = open_.begin(); it != open_.end();) {
    if (seen_at_[it->first] != step_) {
      close(s, it->second);
      seen_at_.erase(it->first);
      it = open_.erase(it);
    } else {
      ++it;
    }
  }
}

nlohmann::json ContactEpisodes::to_json(const System& s) const {
  nlohmann::json out = nlohmann::json::array();
  auto body = [&](int particle, int wall) {
    return particle >= 0 ? nlohmann::json{{"particle", particle}} : nlohmann::json{{"wall", s.walls[wall].wall.name}};
  };
  auto emit = [&](const ContactEpisode& e, bool ongoing) {
    nlohmann::json j{
        {"bodies", {body(e.particle_a, -1), body(e.particle_b, e.wall)}},
        {"start_time", e.start_time},
        {"duration", ongoing ? s.time - e.start_time : e.end_time - e.start_time},
        {"ongoing", ongoing},
        {"max_overlap", e.max_overlap},
        {"max_normal_force", e.max_normal_force},
        {"impact_normal_velocity", e.impact_normal_velocity},
    };
    if (!ongoing) {
      j["separation_normal_velocity"] = e.separation_normal_velocity;
      nlohmann::json sep = nlohmann::json::array();
      sep.push_back({{"normal_velocity", e.a_normal_velocity}, {"tangential_velocity", e.a_tangential_velocity}});
      if (e.particle_b >= 0)
        sep.push_back({{"normal_velocity", e.b_normal_velocity}, {"tangential_velocity", e.b_tangential_velocity}});
      j["separation"] = sep;
    }
    out.push_back(j);
  };
  for (const auto& e : finished_) emit(e, false);
  for (const auto& [key, e] : open_) emit(e, true);
  return out;
}

}  // namespace demcal
