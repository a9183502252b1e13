#pragma once
// A scene that cannot be run: the message names the file, the key (and line) and what was expected.
#include <stdexcept>
#include <string>

namespace sandpile {

struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace sandpile
