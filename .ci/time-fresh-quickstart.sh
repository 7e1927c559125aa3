#!/usr/bin/env bash
# Times the README's quickstart on a fresh Debian 12 (docs/hardening.md, "Cost"): a new
# `debootstrap --variant=minbase bookworm` root with the sources of a Debian 12 cloud image, the
# committed tree of this checkout copied in, then `bash .ci/quickstart.sh` in a chroot, timed
# from its start to the example's last line. Needs root and the network; installs debootstrap.
#
#   .ci/time-fresh-quickstart.sh ROOT [COMMIT]    (ROOT must not exist; COMMIT default HEAD)
#
# The quickstart's output goes to ROOT.log, the time to its last line.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=${1:?usage: time-fresh-quickstart.sh ROOT [COMMIT]}
COMMIT=${2:-HEAD}
[ -e "$ROOT" ] && { echo "time-fresh-quickstart: $ROOT exists" >&2; exit 2; }
command -v debootstrap >/dev/null || apt-get install -y -qq debootstrap
debootstrap --variant=minbase bookworm "$ROOT" http://deb.debian.org/debian >/dev/null
rm -f "$ROOT/etc/apt/sources.list"
cat >"$ROOT/etc/apt/sources.list.d/debian.sources" <<'SOURCES'
Types: deb
URIs: http://deb.debian.org/debian
Suites: bookworm bookworm-updates
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg

Types: deb
URIs: http://deb.debian.org/debian-security
Suites: bookworm-security
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SOURCES
cp /etc/resolv.conf "$ROOT/etc/resolv.conf"
# No service starts inside the chroot.
printf '#!/bin/sh\nexit 101\n' >"$ROOT/usr/sbin/policy-rc.d"
chmod +x "$ROOT/usr/sbin/policy-rc.d"
git archive --format=tar --prefix=rcl/ "$COMMIT" | tar -x -C "$ROOT/root"
for m in proc sys dev dev/pts; do mount --bind "/$m" "$ROOT/$m"; done
trap 'for m in dev/pts dev sys proc; do umount "$ROOT/$m" 2>/dev/null || true; done' EXIT
LOG="$ROOT.log"
start=$(date +%s%N)
status=0
chroot "$ROOT" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin TERM=dumb \
  bash -c 'cd /root/rcl && bash .ci/quickstart.sh' >"$LOG" 2>&1 || status=$?
end=$(date +%s%N)
echo "quickstart rc=$status wall=$(((end - start) / 1000000)) ms load=$(cut -d' ' -f1-3 /proc/loadavg)" |
  tee -a "$LOG"
exit $status
