#!/usr/bin/env bash
# without-ode.sh COMMAND...: runs COMMAND with ODE uninstalled for it. In a private mount
# namespace (unshare --mount) an overlay over /usr hides every file and directory of Debian's
# libode-dev and libode8 (headers, libode.so/.a, ode.pc, ode-config: `dpkg -L`) as if the
# packages had been removed; outside the namespace nothing changes. COMMAND is not run unless
# ODE is really gone inside (no file of the packages, `pkg-config ode` unknown). Root, or
# unprivileged user namespaces, are needed for the mount.
set -euo pipefail
[ $# -gt 0 ] || { echo "usage: without-ode.sh COMMAND..." >&2; exit 2; }

if [ "${INCONTACT_WITHOUT_ODE:-}" != inside ]; then
  packages="libode-dev libode8"
  dpkg-query -W $packages >/dev/null 2>&1 || { echo "without-ode.sh: $packages not installed: nothing to hide" >&2; exit 1; }
  # What to hide: each path of the packages, or its directory when only they own it.
  hide=()
  while IFS= read -r path; do
    case "$path" in /usr/?*) ;; *) continue ;; esac
    if [ -d "$path" ] && [ ! -L "$path" ]; then
      owners=$(dpkg-query -S "$path" 2>/dev/null | sed 's/: .*//' | tr ', ' '\n\n' | sed '/^$/d' | sort -u)
      [ -n "$owners" ] && ! grep -qvxE 'libode-dev|libode8' <<<"$owners" && hide+=("$path")
    elif [ -e "$path" ] || [ -L "$path" ]; then
      hide+=("$path")
    fi
  done < <(dpkg-query -L $packages)
  scratch=$(mktemp -d /tmp/without-ode.XXXXXX)
  if [ "$(id -u)" -eq 0 ]; then ns=(unshare --mount --propagation private)
  else ns=(unshare --user --map-root-user --mount --propagation private); fi
  set +e
  INCONTACT_WITHOUT_ODE=inside WITHOUT_ODE_SCRATCH=$scratch WITHOUT_ODE_PATHS="${hide[*]}" \
    "${ns[@]}" bash "$0" "$@"
  rc=$?
  set -e
  rmdir "$scratch" 2>/dev/null || true
  exit $rc
fi

# Inside the namespace: whiteouts (character devices 0/0) in a tmpfs upper layer.
scratch=$WITHOUT_ODE_SCRATCH
mount -t tmpfs without-ode "$scratch"
mkdir "$scratch/upper" "$scratch/work"
read -r -a paths <<<"$WITHOUT_ODE_PATHS"
for path in "${paths[@]}"; do
  rel=${path#/usr/}
  parent=$(dirname "$rel")
  # a path under a directory already hidden is hidden with it
  covered=0
  for other in "${paths[@]}"; do [[ "$path" == "$other"/* ]] && covered=1 && break; done
  [ "$covered" -eq 1 ] && continue
  mkdir -p "$scratch/upper/$parent"
  mknod "$scratch/upper/$rel" c 0 0
done
mount -t overlay without-ode -o "lowerdir=/usr,upperdir=$scratch/upper,workdir=$scratch/work" /usr

still=()
for path in "${paths[@]}"; do
  if [ -e "$path" ] || [ -L "$path" ]; then still+=("$path"); fi
done
if [ ${#still[@]} -ne 0 ]; then echo "without-ode.sh: still visible: ${still[*]}" >&2; exit 1; fi
if pkg-config --exists ode 2>/dev/null; then echo "without-ode.sh: pkg-config still finds ode" >&2; exit 1; fi
echo "without-ode.sh: ODE hidden (${#paths[@]} paths of libode-dev, libode8): $*" >&2
exec "$@"
