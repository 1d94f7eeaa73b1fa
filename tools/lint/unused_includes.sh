#!/usr/bin/env bash
# The include cleaner: include-what-you-use over every source file outside
# tests/ (from BUILD/compile_commands.json), failing on each of the
# project's own headers ("engine/model.hpp") it says nothing in the file
# uses. Its advice to add includes (for what a file gets through another
# header) is not enforced, and the libraries' headers (<...>) are left to
# the compiler: IWYU 0.18 predates GCC 12's header layout and calls
# <sstream> unused beside std::stringstream, and Eigen's Core declares
# cross() and inverse() that Geometry and LU define, which it cannot see.
# A header whose contract includes another's types says so with
# "// IWYU pragma: export" (the loader's SceneError).
#
#   tools/lint/unused_includes.sh [BUILD]      (default: build)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/../.."
build=${1:-build}
jobs=$(nproc 2>/dev/null || echo 2)
mapfile -t sources < <(git ls-files '*.cpp' | grep -v '^tests/')
out=$(iwyu_tool -j "$jobs" -p "$build" "${sources[@]}" -- -Xiwyu --mapping_file="$PWD/tools/lint/iwyu.imp" \
  -Xiwyu --no_fwd_decls -Xiwyu --quoted_includes_first 2>&1 || true)
# "FILE should remove these lines:" then "- #include ...  // lines N-N" until a blank line.
unused=$(printf '%s\n' "$out" | awk '
  / should remove these lines:$/ { file = $1; removing = 1; next }
  removing && /^$/ { removing = 0; next }
  removing && /^- #include "/ { sub(/^- /, ""); print file ": unused " $0 }')
if [ -n "$unused" ]; then
  printf '%s\n' "$unused" >&2
  echo "unused_includes: $(printf '%s\n' "$unused" | wc -l) includes nothing uses (remove them)" >&2
  exit 1
fi
echo "unused_includes: none in ${#sources[@]} files"
