#include "scene/toml_guard.hpp"

namespace swish {

namespace {

// A small TOML lexer: enough to know whether a byte is inside a string, a
// comment, a value's brackets or a table header.
class Lexer {
 public:
  explicit Lexer(std::string_view t) : t_(t) {}

  std::optional<TomlGuardError> run() {
    while (i_ < t_.size()) {
      if (auto e = line()) return e;
    }
    return std::nullopt;
  }

 private:
  bool at(std::string_view s) const { return t_.substr(i_, s.size()) == s; }
  char peek() const { return i_ < t_.size() ? t_[i_] : '\0'; }
  void next() {
    if (t_[i_] == '\n') {
      ++line_;
      line_start_ = i_ + 1;
    }
    ++i_;
  }
  TomlGuardError error(std::string message) const {
    return {line_, static_cast<int>(i_ - line_start_) + 1, std::move(message)};
  }
  std::optional<TomlGuardError> non_ascii() const {
    return error("a non-ASCII character outside a string or comment (TOML allows them only there)");
  }

  // A string from its opening quote to its closing one.
  std::optional<TomlGuardError> string() {
    const char q = peek();
    const bool multi = at(q == '"' ? "\"\"\"" : "'''");
    const std::string_view close = multi ? (q == '"' ? "\"\"\"" : "'''") : std::string_view(&t_[i_], 1);
    i_ += multi ? 3 : 1;
    while (i_ < t_.size()) {
      if (q == '"' && peek() == '\\') {
        next();
        if (i_ < t_.size()) next();
        continue;
      }
      if (!multi && peek() == '\n') return std::nullopt;  // unterminated: toml++ reports it
      if (at(close)) {
        i_ += close.size();
        // A multi-line string may end in up to two more quotes.
        if (multi)
          for (int k = 0; k < 2 && peek() == q; ++k) ++i_;
        return std::nullopt;
      }
      next();
    }
    return std::nullopt;
  }

  void comment() {
    while (i_ < t_.size() && peek() != '\n') ++i_;
  }

  // One logical line: a header, or key = value (values may span lines).
  std::optional<TomlGuardError> line() {
    while (peek() == ' ' || peek() == '\t') ++i_;
    if (peek() == '[') return header();
    int depth = 0;  // brackets and braces open in a value
    while (i_ < t_.size()) {
      const char c = peek();
      if (c == '"' || c == '\'') {
        if (auto e = string()) return e;
        continue;
      }
      if (c == '#') {
        comment();
        continue;
      }
      if (static_cast<unsigned char>(c) >= 0x80) return non_ascii();
      if (c == '[' || c == '{') ++depth;
      if ((c == ']' || c == '}') && depth > 0) --depth;
      next();
      if (c == '\n' && depth == 0) return std::nullopt;
    }
    return std::nullopt;
  }

  // [a.b] or [[a.b]]: closed on the same line.
  std::optional<TomlGuardError> header() {
    const int line = line_;
    const std::size_t col = i_ - line_start_;
    next();
    while (i_ < t_.size()) {
      const char c = peek();
      if (c == '"' || c == '\'') {
        if (auto e = string()) return e;
        continue;
      }
      if (c == '\n' || c == '#') break;
      if (static_cast<unsigned char>(c) >= 0x80) return non_ascii();
      if (c == ']') {
        next();
        if (peek() == ']') next();
        // The rest of the line: a comment or nothing (toml++ checks which).
        while (i_ < t_.size() && peek() != '\n') {
          if (peek() == '#') {
            comment();
            break;
          }
          if (static_cast<unsigned char>(peek()) >= 0x80) return non_ascii();
          ++i_;
        }
        return std::nullopt;
      }
      next();
    }
    return TomlGuardError{line, static_cast<int>(col) + 1, "a table header must close with ']' on its own line"};
  }

  std::string_view t_;
  std::size_t i_ = 0, line_start_ = 0;
  int line_ = 1;
};

}  // namespace

std::optional<TomlGuardError> toml_guard(std::string_view text) { return Lexer(text).run(); }

}  // namespace swish
