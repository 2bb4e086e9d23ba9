#!/usr/bin/env bash
# ctest Gis.ExportAndStudyReport: python/tests/test_gis_report.py (GIS layers through ogrinfo and
# pyproj, the HTML report in headless Chromium; docs/gis.md) against BUILD/ftsim, with the
# project's venv (.venv, or $FTSIM_VENV). The screenshot goes to BUILD/test_artifacts/.
# Fails (never skips) when a tool is missing: tools/setup.sh installs them.
# Usage: tools/test_gis.sh BUILD_DIR
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:?usage: tools/test_gis.sh BUILD_DIR}"
venv="${FTSIM_VENV:-$here/.venv}"
for t in ogrinfo chromium; do
  command -v "$t" >/dev/null || { echo "test_gis: $t is not installed: run tools/setup.sh" >&2; exit 1; }
done
[ -x "$venv/bin/python" ] || { echo "test_gis: no Python venv at $venv: run tools/setup.sh (or set FTSIM_VENV)" >&2; exit 1; }
cd "$here"
FTSIM_CLI="$build/ftsim" FTSIM_ARTIFACTS="$build/test_artifacts" \
  exec "$venv/bin/python" -m pytest -q -p no:cacheprovider python/tests/test_gis_report.py
