#!/usr/bin/env bash
# Installs the Debian packages of scripts/debian-packages.txt that are missing, for one tier:
#   scripts/setup.sh run    what building and running needs (the lines above the "---- test:" line)
#   scripts/setup.sh test   that and the test-only packages (the whole file)
# Quiet and quick when everything is there. Needs root (or sudo) only when something is missing.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tier=${1:-test}
case $tier in
  run) mapfile -t wanted < <(sed '/^# ---- test:/q' "$here/debian-packages.txt" | grep -vE '^\s*(#|$)') ;;
  test) mapfile -t wanted < <(grep -vE '^\s*(#|$)' "$here/debian-packages.txt") ;;
  *) echo "usage: scripts/setup.sh run|test" >&2; exit 2 ;;
esac
missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "setup ($tier): installing ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
