#pragma once
// The error type of bad scene input: the message names the file, the key and the line.
#include <stdexcept>
#include <string>

namespace impactdem {

// A bad scene: the message names the file, the line and the key, e.g.
//   scenes/x.toml:4:6: [contact] kn: must be > 0 (got -5)
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace impactdem
