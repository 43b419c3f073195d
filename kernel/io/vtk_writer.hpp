#pragma once
// ParaView output: one XML PolyData (.vtp) file per frame for the particles and one for the walls,
// tied together by .pvd collections that carry the simulated time of each frame.
#include <string>
#include <vector>

#include "kernel/sim/system.hpp"

namespace demcal {

class VtkSeries {
 public:
  // Creates `directory` (and parents). Throws InputError when it cannot.
  explicit VtkSeries(std::string directory);
  void write_frame(const System& s);
  // Rewrites the .pvd collections; called after each frame so a killed run still opens.
  void write_collections() const;
  const std::string& directory() const { return dir_; }
  int frames() const { return static_cast<int>(times_.size()); }

 private:
  std::string dir_;
  std::vector<double> times_;
  bool has_walls_ = false;
};

}  // namespace demcal
