#include "kernel/scenes/scene_dispatch.hpp"

#include "kernel/common/input_error.hpp"
#include "kernel/json/json_reader.hpp"
#include "kernel/scenes/angle_of_repose.hpp"
#include "kernel/scenes/custom_scene.hpp"
#include "kernel/scenes/draft_force.hpp"
#include "kernel/scenes/lining.hpp"
#include "kernel/scenes/penetration.hpp"

namespace demcal {

nlohmann::json run_scene_file(const nlohmann::json& root, const std::string& file) {
  JsonReader r(file);
  if (!root.is_object()) {
    r.error("", "expected a scene object, got " + json_type_name(root));
    r.throw_if_errors();
  }
  const std::string test = r.string(root, "", "test").value_or("");
  r.throw_if_errors();
  if (test == "custom") return run_custom_scene(read_custom_scene(root, file));
  if (test == "angle_of_repose") return run_angle_of_repose(read_angle_of_repose(root, file));
  if (test == "penetration") return run_penetration(read_penetration(root, file));
  if (test == "draft_force") return run_draft_force(read_draft_force(root, file));
  if (test == "lining") return run_lining(read_lining(root, file));
  throw InputError(input_message(file, "/test", "unknown test '" + test + "'; known: custom, angle_of_repose, penetration, draft_force, lining"));
}

}  // namespace demcal
