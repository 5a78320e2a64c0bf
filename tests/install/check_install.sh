#!/usr/bin/env bash
# Installs a build into a prefix and uses it as a user would, from a folder
# outside the source and build folders, with a PATH that holds the prefix's
# bin/ and no build folder:
#  - the installed programs (stripped of debug info) hold no path into the
#    source or build folder (a sanitized build's instrumentation names its
#    source files for its reports: there, the build folder and the prefix
#    only);
#  - moved to another place after the install, the prefix still works:
#    grainlog-sim runs the prefix's own examples/quick.ini, inspect reads the
#    log, compare draws its figure with the installed Python package;
#  - the three programs' --version and the installed Python package's
#    version are one number, the project's (CMakeLists.txt);
#  - the consumer (tests/consumer) builds against the prefix with
#    find_package(grainlog) and counts the log's slip events and its first
#    snapshot's grains as inspect does.
#   tests/install/check_install.sh SOURCE_DIR BUILD_DIR WORK_DIR [CONSUMER_LINK_FLAGS]
# WORK_DIR is emptied first; CONSUMER_LINK_FLAGS are what the build's own
# programs link with beyond the libraries (a sanitizer's runtime; given, the
# build is taken for a sanitized one). Exit 0 only when every check passes.
set -euo pipefail
source_dir=$(cd "$1" && pwd)
build_dir=$(cd "$2" && pwd)
work=$3
consumer_link_flags=${4:-}
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd)
fail() { echo "check_install: $*" >&2; exit 1; }

cmake --install "$build_dir" --prefix "$work/staged" --strip > "$work/install.log"
mv "$work/staged" "$work/prefix"  # nothing may hold the path it was installed to
prefix=$work/prefix
for program in grainlog-sim grainlog-reanalyze grainlog-campaign; do
  [ -x "$prefix/bin/$program" ] || fail "cmake --install put no $program into bin/"
  folders=("$build_dir" "$work/staged")
  [ -n "$consumer_link_flags" ] || folders+=("$source_dir")
  for folder in "${folders[@]}"; do
    ! grep -qaF "$folder" "$prefix/bin/$program" || fail "the installed $program holds the path $folder"
  done
done
for installed in include/grainlog/log_format/run_log.h lib*/cmake/grainlog/grainlogConfig.cmake \
                 share/doc/grainlog/examples/quick.ini share/man/man1/grainlog-sim.1.gz \
                 share/bash-completion/completions/grainlog-reanalyze; do
  compgen -G "$prefix/$installed" > /dev/null || fail "cmake --install put no $installed into the prefix"
done

# A user's shell: the prefix's programs first, no build folder, Python's own
# path only (the programs find their package themselves).
run() { (cd "$work" && env -u PYTHONPATH -u GRAINLOG_SIM -u GRAINLOG_REANALYZE PATH="$prefix/bin:/usr/bin:/bin" "$@"); }

version=$(sed -n 's/^project(grainlog VERSION \([0-9.]*\).*/\1/p' "$source_dir/CMakeLists.txt")
[ -n "$version" ] || version=$(head -n 1 "$source_dir/python/grainlog/VERSION")
for program in grainlog-sim grainlog-reanalyze grainlog-campaign; do
  said=$(run "$program" --version)
  [[ $said == "$program $version "* ]] || fail "$program --version says '$said', not version $version"
done
python_dir=$(compgen -G "$prefix/lib/python3*/dist-packages")
python_version=$(run env PYTHONPATH="$python_dir" /usr/bin/python3 -c 'import grainlog; print(grainlog.__version__)')
[ "$python_version" = "$version" ] || fail "the installed Python package says version $python_version, not $version"

# The completion, as bash-completion loads it, completes the program's keys.
completed=$(run bash -c '. "$1"; COMP_WORDS=(grainlog-sim --grains.co); COMP_CWORD=1; _grainlog_sim; echo "${COMPREPLY[*]}"' \
  completion "$prefix/share/bash-completion/completions/grainlog-sim")
[ "$completed" = "--grains.count" ] || fail "the installed completion completes --grains.co as '$completed'"

run grainlog-sim "$prefix/share/doc/grainlog/examples/quick.ini" --output.dir=quick > "$work/sim.log"
run grainlog-reanalyze inspect quick > "$work/inspect.txt"
run grainlog-reanalyze compare quick --no-multiscale --out compare > "$work/compare.log" 2>&1 ||
  fail "the installed grainlog-reanalyze compare failed: $(cat "$work/compare.log")"
[ -s "$work/compare/compare.png" ] || fail "compare drew no figure with the installed Python package"

cmake -S "$source_dir/tests/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_EXE_LINKER_FLAGS="$consumer_link_flags" > "$work/consumer.log"
cmake --build "$work/consumer" >> "$work/consumer.log"
"$work/consumer/count_log" "$work/quick" > "$work/count.txt"
events=$(sed -n 's/^slip events *\([0-9]*\) .*/\1/p' "$work/inspect.txt")
grains=$(sed -n 's/^grains *\([0-9]*\) .*/\1/p' "$work/inspect.txt")
[ -n "$events" ] && [ -n "$grains" ] || fail "no slip event or grain count in inspect's report"
[ "$(cat "$work/count.txt")" = "slip events $events"$'\n'"grains $grains" ] ||
  fail "the consumer counted '$(tr '\n' ' ' < "$work/count.txt")', inspect slip events $events, grains $grains"
echo "check_install: the prefix works moved, $events slip events and $grains grains read by the consumer as by inspect"
