#pragma once
// A pre-check of TOML text for the inputs on which Debian's toml++ 3.3.0
// misbehaves, so that the loader never hands them to it:
//  - a character from U+00A1 to U+0499 where toml++ asks whether it is
//    whitespace (after a value, as in `x = 2.é`): its generated
//    is_non_ascii_horizontal_whitespace() reaches __builtin_unreachable(),
//    undefined behaviour in every build;
//  - a table header that does not close on its own line (`[\nb]`): an
//    assertion fails in builds without NDEBUG.
// Both are errors in TOML anyway (non-ASCII text is allowed only in strings
// and comments; a header is one line), so refusing them first loses nothing.

#include <optional>
#include <string>
#include <string_view>

namespace swish {

struct TomlGuardError {
  int line = 0, column = 0;  // 1-based, in bytes
  std::string message;
};

// The first place where `text` breaks one of those rules, or nullopt.
std::optional<TomlGuardError> toml_guard(std::string_view text);

}  // namespace swish
