#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace swish {

// A scene that cannot be loaded; each message is one line,
// "file:line:col: message" (or "--set k=v: message"). A loader that found
// several mistakes in one pass throws them together: what() is their lines
// joined by newlines, messages() each one.
class SceneError : public std::runtime_error {
 public:
  explicit SceneError(const std::string& message) : std::runtime_error(message), messages_{message} {}
  explicit SceneError(std::vector<std::string> messages)
      : std::runtime_error(join(messages)), messages_(std::move(messages)) {}
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  static std::string join(const std::vector<std::string>& lines) {
    std::string s;
    for (const std::string& l : lines) s += (s.empty() ? "" : "\n") + l;
    return s;
  }
  std::vector<std::string> messages_;
};

}  // namespace swish
