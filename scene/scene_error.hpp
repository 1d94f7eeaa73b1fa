#pragma once
#include <stdexcept>
#include <string>

namespace swish {

// A scene that cannot be loaded; what() is one line, "file:line:col: message".
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace swish
