#pragma once
// Bed preparation shared by the virtual tests: spheres or multi-sphere clumps of one material inserted
// without overlap into a region of a container, settled under gravity, optionally compacted by a lid,
// measured (bulk density, porosity) and cached on disk.
//
// Sizes: one radius, a uniform radius range, or size fractions (each a radius or a range with its mass
// fraction, as a sieve analysis gives them); the draw per body picks a fraction with probability
// proportional to mass fraction / mean body volume, so the bed's mass splits as stated.
// Shapes: spheres, or clump templates (kernel/particles/clump.hpp: single, triangle3, chain4) with number
// fractions; a clump's radius is its member radius, its orientation uniformly random.
// Insertion of sphere beds: a cubic lattice of cells with side 2 R_max (1 + gap), R_max the largest
// radius, filling the region from the bottom up; each cell gets one sphere with its centre jittered
// inside the cell, so no two overlap whatever the draw. A sphere at most half the cell's size shares a
// cell split k x k x k with spheres of its size, so wide size mixes pour densely. Slots outside a
// cylindrical clip or overlapping a wall already in the region (a tool) are skipped.
// Insertion of clump beds: random sequential insertion, member sphere by member sphere. A lattice
// sized by a chain's bounding sphere holds it at a solid fraction of a few percent, so the column stood
// 17 times the bed's height (5.3 m over a 0.31 m bed) and landed overlapping by 30 % of a radius; each body is
// instead tried at random positions in a horizontal band two bounding diameters high, kept where none
// of its members comes within 5 % of another's, and the band moves up half its height after 40 failed
// tries. The column is then at least three times denser (over 12 % solid for that mix), so it stands
// lower and lands slower: the peak overlap of that pour fell from 0.30 to 0.16 of the radius.
// All draws come from one mt19937_64 seeded with `seed`, so a seed fixes the bed.
// Fill height: with `fill_height` (not `count`) the first pour holds the bodies a solid fraction of 0.6
// would need. How densely a bed settles depends on friction and shape (0.44-0.51 for spheres at
// friction 0.3-0.9, so that pour stood 18-36 % too high), so the settled bed is then struck off level
// (bodies whose centres are above the cut that leaves the surface at the fill height are removed) or,
// when it stands too low (dense mixes), topped up with what its measured solid fraction says is
// missing, poured on top; it settles again, and this repeats (at most three times) until the surface
// (BedMetrics) is within half a mean diameter of the fill height.
// Settling: run until the kinetic energy is below `ke_fraction` of the bed's potential energy above the
// floor (sum m g (z - floor_z)), checked every `check_every` seconds after the free-fall time of the
// inserted column, or until `max_time`. A bed that hits max_time is kept but reported as not settled.
// Compaction (optional, bed_compaction.cpp): a flat lid comes down at `speed` until the bulk density
// under it reaches the target or its pressure reaches `max_pressure`; the lid is then removed and the
// bed settles again, so what is reported is the density after spring-back.
// Cache: `<cache_dir>/<key>.bed`, key = FNV-1a 64 of a canonical JSON dump of everything that shaped
// the bed (materials, interactions, model, gravity, time step, container walls, fixed particles,
// particle spec, region, seed, settle and compaction criteria), also kept in the process while the file
// exists (bed_cache.hpp). Both the fresh and the cached path rebuild the returned System from the
// stored body records (velocities zero, no contact history), so a cache hit is bit-identical to a miss.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "kernel/json/json_reader.hpp"
#include "kernel/sim/simulation.hpp"

namespace demcal {

struct SizeFraction {
  double r_lo = 0.0, r_hi = 0.0;  // [m]; equal for one size
  double mass_fraction = 1.0;     // of the bed's mass; fractions are normalised to sum to 1
};

struct ShapeFraction {
  std::string shape = "sphere";  // "sphere" or a clump template name
  double fraction = 1.0;         // of the bodies, by number; normalised to sum to 1
};

struct BedParticles {
  int material = 0;
  double r_lo = 0.0, r_hi = 0.0;  // [m]: smallest and largest (member) radius over all fractions
  std::vector<SizeFraction> sizes;   // empty: one fraction [r_lo, r_hi]
  std::vector<ShapeFraction> shapes; // empty: spheres
  int count = 0;                  // bodies to insert; 0: from fill_height
  double fill_height = 0.0;       // [m] settled surface height above the floor (see "Fill height" in bed.hpp)
  // Mean (member) sphere diameter by number over the size fractions [m]: the length scale scenes size
  // their containers and sampling intervals by.
  double mean_diameter() const;
  bool has_clumps() const;
  std::vector<SizeFraction> size_list() const;    // `sizes`, or the one fraction [r_lo, r_hi]
  std::vector<ShapeFraction> shape_list() const;  // `shapes`, or spheres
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

// A lid pressing the settled bed to a target bulk density [kg/m^3] (seed 001: 1200 kg/m^3).
struct CompactionSpec {
  double bulk_density = 0.0;   // target; 0: no compaction
  double speed = 0.05;         // of the lid [m/s]
  double max_pressure = 50e3;  // [Pa]: the lid stops here whether or not the target is reached
  int lid_material = -1;       // -1: the bed's own material
};

struct CompactionResult {
  bool done = false;            // compaction was asked for and ran
  bool target_reached = false;  // under the lid, before release
  double lid_density = 0.0;     // bulk density under the lid when it stopped [kg/m^3]
  double lid_pressure = 0.0;    // [Pa] when it stopped
  std::int64_t steps = 0;
};

struct BedSpec {
  BedParticles particles;
  BedRegion region;
  SettleCriteria settle;
  CompactionSpec compaction;
  std::uint64_t seed = 1;
  std::string cache_dir = ".demcal-cache/beds";  // empty: no cache
  std::string source_file;  // the scene file it was read from, for messages
};

struct BedMetrics {
  double surface_height = 0.0;  // [m], mean over footprint columns of the highest sphere top
  double bulk_density = 0.0;    // [kg/m^3], sphere mass over footprint area x (surface - floor)
  double porosity = 0.0;        // 1 - sphere volume / that bulk volume
  int particles = 0;            // mobile spheres (clump members counted one by one)
  int bodies = 0;               // mobile spheres and clumps
};

// One inserted body as stored in the cache: a sphere (shape -1) or a clump of shape template `shape`
// (index into BedParticles::shapes) with member radius `radius` and shape-frame orientation.
struct BedBody {
  Vec3 position = Vec3::Zero();  // sphere centre or clump centroid [m]
  double radius = 0.0;           // [m]
  int shape = -1;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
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
  // Largest overlap / smaller radius of any contact in any step of the pour and settling (0 on a cache
  // hit): the margin left to the watchdog's max_overlap_fraction.
  double peak_overlap_fraction = 0.0;
  int top_ups = 0;             // passes that added bodies on top to reach the fill height
  int strike_offs = 0;         // passes that removed the bodies above it
  double wall_seconds = 0.0;   // preparation wall time
  RunStatus status;            // unstable settling is reported here, with the bed left empty
  CompactionResult compaction;
};

// Reads `particles`, `seed`, `settle` and `cache` of a scene file. The region is the scene's to set.
// Recognised: "particles": {"material", "radius" | "radius_range": [lo, hi] | "fractions": [{"radius" |
// "radius_range", "mass_fraction"}, ...], "shape": "sphere" | TEMPLATE | "shapes": [{"shape",
// "fraction"}, ...], "count" | "fill_height"}, "seed", "settle": {"ke_fraction", "max_time",
// "check_every"}, "compact": {"bulk_density", "speed", "max_pressure", "lid_material"},
// "cache": {"dir"} or false.
BedSpec read_bed_spec(JsonReader& r, const nlohmann::json& root, const MaterialTable& materials);

// The cache key of a bed built on `base` (which holds materials, model, settings incl. time step,
// walls and any fixed particles).
std::string bed_key(const System& base, const BedSpec& spec);

// Settling as every bed does it (see "Settling" above): runs `sim` until the kinetic energy is below
// criteria.ke_fraction of the potential energy, both from `energies(system, ke, pe)` [J], checked every
// check_every once the simulated time passes `wait` [s], at most max_time; `peak_overlap` keeps the
// largest overlap fraction seen. True when settled; false at max_time or when the run went unstable.
bool settle_to_rest(Simulation& sim, const SettleCriteria& criteria, double wait, double& peak_overlap,
                    const std::function<void(const System&, double&, double&)>& energies);

// Kinetic energy of the mobile bodies (input ids >= first_mobile, clumps from first_clump) and their
// potential energy above the floor at floor_z [J], as settling measures them; a clump counts as one
// rigid body (its members' velocities are not independent).
void bed_energies(const System& s, int first_mobile, int first_clump, double floor_z, double& ke, double& pe);

// Inserts, settles and measures, or loads from the cache. `base.settings.time_step` must be resolved.
Bed prepare_bed(const System& base, const BedSpec& spec);

// Height above the floor of the top of the loose inserted column (before settling) [m]: containers
// must reach this high, or spheres spill over the open top while the column collapses.
double inserted_height(const BedSpec& spec);

// Bulk density and porosity of the particles with ids >= first_mobile, see BedMetrics. Solid volume is
// mass / density, so overlapping clump members count once.
BedMetrics measure_bed(const System& s, int first_mobile, const BedRegion& region);

std::uint64_t fnv1a64(const std::string& bytes);

}  // namespace demcal
