#!/usr/bin/env bash
# Builds grainlog's Debian package and tests it as the user of a fresh
# Debian 12 machine would:
#  1. a Release build for plain x86-64 (any amd64 machine runs it) under
#     /usr, and `cpack -G DEB` of its install: grainlog_VERSION_ARCH.deb;
#  2. lintian on the package: no error;
#  3. in a fresh Debian 12 root (scripts/fresh_root.sh): `apt-get install
#     ./grainlog_*.deb`, the quick example run by the installed grainlog-sim
#     from /usr/share/doc/grainlog/examples, its log inspected and
#     summarized, the summary opened by the installed Python package, and
#     the consumer (tests/consumer) built against /usr with
#     find_package(grainlog), counting what inspect counts.
# Prints what the package installs, its size and its Depends. Installs what
# it needs first (scripts/setup.sh's packages, lintian and debootstrap); needs
# root for the fresh root.
#   scripts/check_package.sh [WORK_DIR]      (default: build-package; emptied first)
# GRAINLOG_PRISTINE_ROOT: a Debian 12 root made before, copied in place of
# debootstrap. GRAINLOG_CMAKE_ARGS: more arguments for the package's build.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
work=${1:-$root/build-package}
rm -rf "$work"
mkdir -p "$work"
work=$(cd "$work" && pwd)
say() { echo "check_package: $*"; }
fail() { echo "check_package: $*" >&2; exit 1; }

GRAINLOG_EXTRA_PACKAGES="lintian debootstrap ${GRAINLOG_EXTRA_PACKAGES:-}" GRAINLOG_PACKAGES_ONLY=1 "$root/scripts/setup.sh"
say "building for x86-64 under /usr"
# shellcheck disable=SC2086
cmake -S "$root" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr -DGRAINLOG_X86_64_V3=OFF \
  -DGRAINLOG_BUILD_TESTS=OFF -DGRAINLOG_BUILD_BENCH=OFF ${GRAINLOG_CMAKE_ARGS:-} > "$work/configure.log"
cmake --build "$work/build" -j "$(nproc 2>/dev/null || echo 2)" > "$work/build.log"
(cd "$work/build" && cpack -G DEB > "$work/cpack.log" 2>&1)
package=$(compgen -G "$work/build/grainlog_*.deb") || fail "cpack made no grainlog_*.deb (see $work/cpack.log)"
say "$(basename "$package"): $(du -k "$package" | cut -f1) kB, installed $(dpkg-deb -f "$package" Installed-Size) kB"
say "Depends: $(dpkg-deb -f "$package" Depends)"
say "installs:"
dpkg-deb -c "$package" | awk '$1 !~ /^d/ {print $6}' | sed -E 's#^\./(usr/[^/]+/[^/]+)/.*#/\1/#; s#^\./#/#' |
  sort | uniq -c | awk '{printf "  %4d  %s\n", $1, $2}'

say "lintian"
lintian --fail-on error --tag-display-limit 0 "$package" > "$work/lintian.txt" 2> /dev/null ||
  { sed 's/^/  /' "$work/lintian.txt"; fail "lintian reports an error"; }
if [ -s "$work/lintian.txt" ]; then sed 's/^/  /' "$work/lintian.txt"; else echo "  no error, no warning"; fi

target=$work/root
say "a fresh Debian 12 root in $target"
# shellcheck source=scripts/fresh_root.sh
. "$root/scripts/fresh_root.sh"
fresh_root_make "$target" > "$work/root.log"
trap 'fresh_root_unmount "$target"' EXIT
fresh_root_mount "$target"
cp "$package" "$target/tmp/"
cp -r "$root/tests/consumer" "$target/tmp/consumer"
in_root() {
  chroot "$target" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
    DEBIAN_FRONTEND=noninteractive bash -euo pipefail -c "$1"
}
in_root "apt-get update -qq && apt-get install -y -qq ./tmp/$(basename "$package")" > "$work/apt.log" 2>&1 ||
  fail "apt-get install of the package failed (see $work/apt.log)"
say "installed; the quick example with the installed programs"
in_root 'cd /tmp && grainlog-sim --version && grainlog-sim /usr/share/doc/grainlog/examples/quick.ini --output.dir=quick > sim.log &&
         grainlog-reanalyze inspect quick | sed -n "1,13p" &&
         grainlog-reanalyze summarize quick --out quick.h5 > summarize.log 2>&1 &&
         python3 -c "import grainlog; s = grainlog.open_summary(\"quick.h5\"); print(\"python: grainlog\", grainlog.__version__, \"summary of run\", s.run_id)"' |
  sed 's/^/  /'
say "the consumer against /usr"
in_root 'apt-get install -y -qq --no-install-recommends cmake g++ make libhdf5-dev libboost-program-options-dev zlib1g-dev' \
  >> "$work/apt.log" 2>&1
in_root 'cmake -S /tmp/consumer -B /tmp/consumer-build > /tmp/consumer.log && cmake --build /tmp/consumer-build >> /tmp/consumer.log &&
         /tmp/consumer-build/count_log /tmp/quick' > "$work/count.txt"
inspect=$(in_root 'grainlog-reanalyze inspect /tmp/quick')
events=$(sed -n 's/^slip events *\([0-9]*\) .*/\1/p' <<< "$inspect")
grains=$(sed -n 's/^grains *\([0-9]*\) .*/\1/p' <<< "$inspect")
[ "$(cat "$work/count.txt")" = "slip events $events"$'\n'"grains $grains" ] ||
  fail "the consumer counted '$(tr '\n' ' ' < "$work/count.txt")', inspect slip events $events, grains $grains"
say "the consumer read $events slip events and $grains grains, as inspect"
fresh_root_unmount "$target"
trap - EXIT
say "passed in $SECONDS s"
