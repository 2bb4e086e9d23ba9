#!/usr/bin/env bash
# Reruns the Q-Flex LNG calibration (config/calibration/qflex_lng.xml) into a temporary folder and
# compares every file it writes with the committed config/ships/qflex_lng, byte for byte.
#   tools/check_calibration.sh [path/to/ftsim]
# Exit 0: the committed calibrated ship is exactly what `ftsim calibrate` writes.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
ftsim="${1:-$here/build/ftsim}"
out="$(mktemp -d "${TMPDIR:-/tmp}/ftsim_check_calibration.XXXXXX")"
trap 'rm -rf "$out"' EXIT
cd "$here"
"$ftsim" calibrate config/calibration/qflex_lng.xml --output "$out/qflex_lng" --quiet >/dev/null
diff -r "$out/qflex_lng" config/ships/qflex_lng
echo "check_calibration: config/ships/qflex_lng is what ftsim calibrate writes (byte for byte)"
