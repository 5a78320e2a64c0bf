# Sourced by the scripts that test in a fresh Debian 12 root (CI's clean
# machine, the installed package): making the root, and the kernel's file
# systems mounted in it while it is used. Needs root and debootstrap.

# fresh_root_make TARGET: a minimal bookworm root with git, made with
# debootstrap, or copied from GRAINLOG_PRISTINE_ROOT when that is set (a
# root made so before), with this machine's package sources and resolver.
fresh_root_make() {
  local target=$1
  if [ -n "${GRAINLOG_PRISTINE_ROOT:-}" ]; then
    cp -a "$GRAINLOG_PRISTINE_ROOT" "$target"
  else
    debootstrap --variant=minbase --include=git,ca-certificates bookworm "$target" http://deb.debian.org/debian
  fi
  # The host's package sources (with its updates and security suites), as
  # a CI image has them.
  if [ -d /etc/apt/sources.list.d ] && ls /etc/apt/sources.list.d/*.sources > /dev/null 2>&1; then
    rm -f "$target/etc/apt/sources.list"
    cp /etc/apt/sources.list.d/*.sources "$target/etc/apt/sources.list.d/"
  fi
  cp /etc/resolv.conf "$target/etc/resolv.conf"
}

fresh_root_mount() {
  local target=$1
  mount -t proc proc "$target/proc"
  mount -t sysfs sys "$target/sys"
  mount --bind /dev "$target/dev"
  mount --bind /dev/pts "$target/dev/pts"
}

fresh_root_unmount() {
  local target=$1 m
  for m in dev/pts dev proc sys; do umount -l "$target/$m" 2> /dev/null || true; done
}
