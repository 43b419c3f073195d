#include "kernel/scenes/bed_cache.hpp"

#include <chrono>
#include <filesystem>
#include <fstream>

namespace demcal {

namespace fs = std::filesystem;

namespace {

struct StoredBed {
  std::string key;
  std::vector<BedBody> bodies;
  CompactionResult compaction;
};

// The beds of this process's cache files, by file name.
KeptBeds<StoredBed>& kept_files() {
  static KeptBeds<StoredBed> kept(4);
  return kept;
}

bool read_bed_file(const std::string& file, const std::string& key, std::vector<BedBody>& bodies,
                   CompactionResult& compaction) {
  std::ifstream in(file);
  if (!in) return false;
  std::string magic, version, word, stored_key;
  long n = -1;
  in >> magic >> version >> word >> stored_key >> word >> compaction.done >> compaction.target_reached >>
      compaction.lid_density >> compaction.lid_pressure >> compaction.steps >> word >> n;
  if (!in || magic != "demcal-bed" || version != "2" || stored_key != key || n < 0) return false;
  bodies.assign(size_t(n), BedBody{});
  for (BedBody& b : bodies) {
    double w, x, y, z;
    in >> b.position.x() >> b.position.y() >> b.position.z() >> b.radius >> b.shape >> w >> x >> y >> z;
    b.orientation = Eigen::Quaterniond(w, x, y, z);
  }
  return bool(in);
}

void write_bed_file(const std::string& file, const std::string& key, const std::vector<BedBody>& bodies,
                    const CompactionResult& compaction) {
  std::error_code ec;
  fs::create_directories(fs::path(file).parent_path(), ec);
  const std::string tmp = file + ".tmp" + std::to_string(std::chrono::steady_clock::now().time_since_epoch().count());
  {
    std::ofstream out(tmp);
    if (!out) return;
    out.precision(17);
    out << "demcal-bed 2\nkey " << key << "\ncompaction " << compaction.done << ' ' << compaction.target_reached << ' '
        << compaction.lid_density << ' ' << compaction.lid_pressure << ' ' << compaction.steps << "\nbodies "
        << bodies.size() << '\n';
    for (const BedBody& b : bodies) {
      const Eigen::Quaterniond& q = b.orientation;
      out << b.position.x() << ' ' << b.position.y() << ' ' << b.position.z() << ' ' << b.radius << ' ' << b.shape << ' '
          << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << '\n';
    }
    if (!out) return;
  }
  fs::rename(tmp, file, ec);
  if (ec) fs::remove(tmp, ec);
}

}  // namespace

bool load_bed_cache(const std::string& file, const std::string& key, std::vector<BedBody>& bodies,
                    CompactionResult& compaction) {
  // Kept only while the file is there: removing the cache folder prepares the bed afresh, as without
  // the in-process layer.
  std::error_code ec;
  if (const auto kept = kept_files().find(file); kept && kept->key == key && fs::exists(file, ec)) {
    bodies = kept->bodies;
    compaction = kept->compaction;
    return true;
  }
  if (!read_bed_file(file, key, bodies, compaction)) return false;
  kept_files().store(file, std::make_shared<const StoredBed>(StoredBed{key, bodies, compaction}));
  return true;
}

void store_bed_cache(const std::string& file, const std::string& key, const std::vector<BedBody>& bodies,
                     const CompactionResult& compaction) {
  write_bed_file(file, key, bodies, compaction);
  kept_files().store(file, std::make_shared<const StoredBed>(StoredBed{key, bodies, compaction}));
}

}  // namespace demcal
