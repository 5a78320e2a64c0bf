#!/usr/bin/env bash
# Runs the test command as CI does: a clean clone of COMMIT in a fresh
# Debian 12 root that has nothing but git, `bash .ci/run` there, every
# line of its output stamped with the seconds since the start, and the
# wall time at the end. Needs root and debootstrap (Debian's package).
#   scripts/ci_in_fresh_root.sh ROOT_DIR [COMMIT]   (default HEAD)
# ROOT_DIR must not exist; it is made with debootstrap, or copied from
# GRAINLOG_PRISTINE_ROOT when that is set (a root made so before; one this
# script ran in, kept with GRAINLOG_KEEP_ROOT=1, gives the run on a machine
# that already has the packages: its clone is removed first), and removed
# afterwards unless GRAINLOG_KEEP_ROOT=1. The stamped output goes to
# ROOT_DIR.log.
set -euo pipefail
# The whole script is one block, read before it runs: an edit of this file
# while a run takes its half hour cannot change what the run does.
{
root=$(cd "$(dirname "$0")/.." && pwd)
target=${1:?usage: scripts/ci_in_fresh_root.sh ROOT_DIR [COMMIT]}
commit=$(git -C "$root" rev-parse "${2:-HEAD}")
[ ! -e "$target" ] || { echo "ci_in_fresh_root: $target exists" >&2; exit 2; }

# shellcheck source=scripts/fresh_root.sh
. "$root/scripts/fresh_root.sh"
fresh_root_make "$target"
rm -rf "$target/ci"
trap 'fresh_root_unmount "$target"' EXIT
fresh_root_mount "$target"

git clone -q --no-local "$root" "$target/ci/grainlog"
git -C "$target/ci/grainlog" checkout -q "$commit"

start=$(date +%s)
set +e
chroot "$target" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
  bash -c 'cd /ci/grainlog && bash .ci/run' 2>&1 |
  while IFS= read -r line; do printf -v now '%(%s)T' -1; printf '%5d %s\n' $((now - start)) "$line"; done > "$target.log"
status=${PIPESTATUS[0]}
set -e
end=$(date +%s)
echo "ci_in_fresh_root: $commit exit $status in $((end - start)) s (stamped output: $target.log)"
fresh_root_unmount "$target"
trap - EXIT
[ "${GRAINLOG_KEEP_ROOT:-0}" = 1 ] || rm -rf "$target"
exit "$status"
}
