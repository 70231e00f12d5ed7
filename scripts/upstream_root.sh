# Debian roots for the upstream builds, sourced by scripts/upstream_build.sh (a sid root with
# the -dev packages blender/cycles main needs) and scripts/upstream_gpu.sh (a trixie root with
# the CUDA and HIP compilers). Not a command.
#
#   root_make ROOT SUITE COMPONENTS PKG...
#       ROOT made once with `debootstrap --variant=minbase --components=COMPONENTS SUITE`, from
#       the mirror of scripts/debian_mirror.sh, then PKG... installed with apt-get
#       (--no-install-recommends). The package list is stamped in ROOT/.ltab-packages: a later
#       call with the same list does nothing, one with another list installs it. One maker at a
#       time (ROOT.lock); an interrupted debootstrap leaves ROOT.partial, never a ROOT.
#   root_run ROOT BIND... -- [VAR=value ...] CMD...
#       CMD in ROOT with an empty environment but PATH, HOME=/tmp, LANG and the VAR=value
#       given, each BIND (a host folder) mounted at its own path, a fresh /tmp and /dev/shm, in a
#       private mount namespace: nothing stays mounted on the host.
#
# Both need root (debootstrap, chroot, mount namespaces). The caller sets `prog` (its name, for
# messages) and `here` (the repository).

root_die() { echo "${prog:-upstream_root}: $*" >&2; exit 1; }

root_make() {
  local root=$1 suite=$2 components=$3
  shift 3
  [ "$(id -u)" -eq 0 ] || root_die "making the Debian $suite root $root needs root (debootstrap, chroot, mount namespaces)"
  mkdir -p "$(dirname "$root")"
  # One maker at a time: a second caller waits, then finds the root made.
  exec 9>"$root.lock"
  flock 9
  if [ ! -x "$root/usr/bin/apt-get" ]; then
    command -v debootstrap >/dev/null ||
      { apt-get update -q && DEBIAN_FRONTEND=noninteractive apt-get install -y -q --no-install-recommends debootstrap; }
    local mirror
    mirror=$("$here/scripts/debian_mirror.sh")
    echo "${prog:-upstream_root}: debootstrap --variant=minbase --components=$components $suite $root ($mirror)"
    # Into a side folder first: an interrupted debootstrap never looks like a finished root.
    rm -rf "$root.partial"
    debootstrap --variant=minbase --components="$components" "$suite" "$root.partial" "$mirror" \
      > "$root.debootstrap.log" 2>&1 ||
      root_die "debootstrap failed (log: $root.partial/debootstrap/debootstrap.log)"
    mv "$root.partial" "$root"
  fi
  local want
  want=$(printf '%s\n' "$@" | sort)
  if [ "$(cat "$root/.ltab-packages" 2>/dev/null)" != "$want" ]; then
    echo "${prog:-upstream_root}: installing $* into $root"
    cp /etc/resolv.conf "$root/etc/resolv.conf"
    # apt inside the root wants /proc; a private mount namespace keeps the mount off the host.
    # Check-Valid-Until=false: sid's Release file is valid for a week only, and the mirror here
    # may serve an older snapshot of it (apt then refuses it as expired).
    unshare -m --propagation private /bin/bash -c '
      set -e; r=$1; shift
      mount -t proc proc "$r/proc"
      chroot "$r" apt-get -o Acquire::Check-Valid-Until=false update -q
      DEBIAN_FRONTEND=noninteractive chroot "$r" apt-get install -y -q --no-install-recommends "$@"
      chroot "$r" apt-get clean
    ' _ "$root" "$@" || root_die "apt-get install in $root failed"
    printf '%s' "$want" > "$root/.ltab-packages"
  fi
  exec 9>&-
}

root_run() {
  local root=$1
  shift
  unshare -m --propagation private /bin/bash -c '
    set -e; r=$1; shift
    mount -t proc proc "$r/proc"
    mount -t tmpfs -o mode=1777 tmpfs "$r/tmp"
    mount -t tmpfs -o mode=1777 tmpfs "$r/dev/shm"
    while [ "$1" != -- ]; do mkdir -p "$r$1"; mount --bind "$1" "$r$1"; shift; done
    shift
    exec chroot "$r" /usr/bin/env -i PATH=/usr/local/bin:/usr/bin:/bin HOME=/tmp LANG=C.UTF-8 "$@"
  ' _ "$root" "$@"
}
