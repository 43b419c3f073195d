#pragma once
// Bed preparation shared by the virtual tests: spheres of one material inserted without overlap into a
// region of a container, settled under gravity, measured (bulk density, porosity) and cached on disk.
//
// Insertion: a cubic lattice of cells with side 2 r_max (1 + gap) filling the region from the bottom
// up; each cell gets one sphere with a radius drawn uniformly from [r_lo, r_hi] and its centre jittered
// inside the cell, so no two spheres overlap whatever the draw. All draws come from one mt19937_64
// seeded with `seed`, so a seed fixes the bed.
// Settling: run until the kinetic energy is below `ke_fraction` of the bed's potential energy above the
// floor (sum m g (z - floor_z)), checked every `check_every` seconds after the free-fall time of the
// inserted column, or until `max_time`. A bed that hits max_time is kept but reported as not settled.
// Cache: `<cache_dir>/<key>.bed`, key = FNV-1a 64 of a canonical JSON dump of everything that shaped
// the bed (materials, interactions, model, gravity, time step, container walls, fixed particles,
// particle spec, region, seed, settle criteria). Both the fresh and the cached path rebuild the returned
// System from the stored positions and radii (velocities zero, no contact history), so a cache hit is
// bit-identical to a miss.
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "kernel/json/json_reader.hpp"
#include "kernel/sim/simulation.hpp"

namespace demcal {

struct BedParticles {
  int material = 0;
  double r_lo = 0.0, r_hi = 0.0;  // [m]; equal for a monodisperse bed
  int count = 0;                  // spheres to insert; 0: from fill_height
  double fill_height = 0.0;       // [m] settled height aimed at, assuming a packing fraction of 0.6
  double mean_diameter() const { return r_lo + r_hi; }
};

// Insertion region: a box, optionally clipped to a vertical cylinder (for cylindrical containers).
struct BedRegion {
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // [m]; hi.z caps the lattice only when count is given
  double clip_radius = 0.0;                   // [m]; > 0: centres within clip_radius - r of the axis
  Vec3 clip_axis = Vec3::Zero();              // a point of the vertical clip axis
  double floor_z() const { return lo.z(); }
  double footprint_area() const;              // [m^2]
};

struct SettleCriteria {
  double ke_fraction = 1e-4;  // of the potential energy above the floor
  double max_time = 2.0;      // [s] simulated
  double check_every = 0.01;  // [s] simulated
};

struct BedSpec {
  BedParticles particles;
  BedRegion region;
  SettleCriteria settle;
  std::uint64_t seed = 1;
  std::string cache_dir = ".demcal-cache/beds";  // empty: no cache
};

struct BedMetrics {
  double surface_height = 0.0;  // [m], mean over footprint columns of the highest sphere top
  double bulk_density = 0.0;    // [kg/m^3], sphere mass over footprint area x (surface - floor)
  double porosity = 0.0;        // 1 - sphere volume / that bulk volume
  int particles = 0;            // mobile spheres
};

struct Bed {
  System system;        // base system plus the settled spheres at rest, time 0
  int first_mobile = 0; // the settled spheres have input ids >= first_mobile
  BedMetrics metrics;
  bool from_cache = false;
  bool settled = false;        // ke criterion met (always true for a cached bed: only settled beds are stored)
  std::string cache_file;      // empty when caching is off
  std::string key;             // 16 hex digits
  double settle_time = 0.0;    // [s] simulated (0 on a cache hit)
  std::int64_t settle_steps = 0;
  double wall_seconds = 0.0;   // preparation wall time
  RunStatus status;            // unstable settling is reported here, with the bed left empty
};

// Reads `particles`, `seed`, `settle` and `cache` of a scene file. The region is the scene's to set.
// Recognised: "particles": {"material", "radius" | "radius_range": [lo, hi], "count" | "fill_height"},
// "seed", "settle": {"ke_fraction", "max_time", "check_every"}, "cache": {"dir"} or false.
BedSpec read_bed_spec(JsonReader& r, const nlohmann::json& root, const MaterialTable& materials);

// The cache key of a bed built on `base` (which holds materials, model, settings incl. time step,
// walls and any fixed particles).
std::string bed_key(const System& base, const BedSpec& spec);

// Inserts, settles and measures, or loads from the cache. `base.settings.time_step` must be resolved.
Bed prepare_bed(const System& base, const BedSpec& spec);

// Height above the floor of the top of the loose inserted column (before settling) [m]: containers
// must reach this high, or spheres spill over the open top while the column collapses.
double inserted_height(const BedSpec& spec);

// Bulk density and porosity of the spheres with ids >= first_mobile, see BedMetrics.
BedMetrics measure_bed(const System& s, int first_mobile, const BedRegion& region);

std::uint64_t fnv1a64(const std::string& bytes);

}  // namespace demcal
