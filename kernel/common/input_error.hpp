#pragma once
// Errors in what a user gave us (a JSON file, an STL, a command-line flag).
// Thrown only at the input boundary, never from the hot loop. The message is complete and meant
// for a person: "FILE: /json/path: what was expected, got what was found".
#include <stdexcept>
#include <string>

namespace demcal {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

// "scene.json: /particles/3/radius: must be > 0, got -0.01"
inline std::string input_message(const std::string& file, const std::string& json_path,
                                 const std::string& what) {
  std::string out = file.empty() ? std::string("<input>") : file;
  out += ": ";
  out += json_path.empty() ? std::string("/") : json_path;
  out += ": ";
  out += what;
  return out;
}

}  // namespace demcal
