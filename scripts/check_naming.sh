#!/usr/bin/env bash
# The naming rules of .clang-tidy over every source of the libraries and
# programs. Usage: scripts/check_naming.sh BUILD_DIR (configured with
# -DCMAKE_EXPORT_COMPILE_COMMANDS=ON; CMakeLists.txt turns it on).
set -euo pipefail
build=${1:?usage: scripts/check_naming.sh BUILD_DIR}
cd "$(dirname "$0")/.."
[ -f "$build/compile_commands.json" ] || { echo "check_naming: no $build/compile_commands.json" >&2; exit 2; }
mapfile -t sources < <(git ls-files 'engine/*.cpp' 'log_format/*.cpp' 'reanalysis/*.cpp' 'vocabulary/*.cpp' 'campaign/*.cpp')
printf '%s\n' "${sources[@]}" | xargs -P "$(nproc)" -n 4 clang-tidy -p "$build" --quiet 2>/dev/null
echo "check_naming: ${#sources[@]} sources follow the naming rules"
