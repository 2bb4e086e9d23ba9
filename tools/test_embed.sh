#!/usr/bin/env bash
# The embedding example (examples/embed) against the INSTALLED package (issue 22): install the
# build into a fresh temporary prefix, check the library (SONAME libftsim.so.0, only ftsim_*
# symbols exported), build the example there with find_package(ftsim) and, a second time, with
# pkg-config, and sail the folding line with the thesis's adaptive-PID TRACKCONTROL file and a
# VOLG_BAAN file (the example's own Nomoto ship, not ftsim's).
#   tools/test_embed.sh BUILD_DIR      (run from the source folder; ctest does)
set -euo pipefail
build=$(cd "$1" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
lib=$(find "$tmp/prefix" -name libftsim.so.0 | head -1)
[ -n "$lib" ] || { echo "libftsim.so.0 not installed"; exit 1; }
soname=$(readelf -d "$lib" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')
[ "$soname" = libftsim.so.0 ] || { echo "SONAME is '$soname'"; exit 1; }
others=$(nm -D --defined-only "$lib" | awk '$3 !~ /^ftsim_/ && $3 != "FTSIM_0" {print $3}')
[ -z "$others" ] || { echo "libftsim exports more than ftsim_*: $others" | head -5; exit 1; }
[ -f "$tmp/prefix/include/ftsim/c/ftsim.h" ] || { echo "header not installed"; exit 1; }
# The installed header is C99 on its own.
echo '#include <ftsim/c/ftsim.h>' | cc -std=c99 -Wall -Wextra -Wpedantic -Werror -fsyntax-only \
  -I"$tmp/prefix/include" -x c -
cmake -S examples/embed -B "$tmp/embed" -DCMAKE_PREFIX_PATH="$tmp/prefix" \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$tmp/embed" >/dev/null
pcdir=$(dirname "$(find "$tmp/prefix" -name ftsim.pc | head -1)")
flags=$(PKG_CONFIG_PATH="$pcdir" pkg-config --cflags --libs ftsim)
libdir=$(PKG_CONFIG_PATH="$pcdir" pkg-config --variable=libdir ftsim)
cc -std=c99 -Wall -Wextra -Werror examples/embed/embed.c $flags -Wl,-rpath,"$libdir" -lm \
  -o "$tmp/embed_pc"
# Neither program may find the build tree's library.
if ldd "$tmp/embed/embed" | grep -q "$build"; then echo "linked against the build tree"; exit 1; fi
# Each must reach the end of its track with |cross-track error| below half a beam all the way.
# Adaptive PID with the thesis's 7.4.2 gains, Q-Flex at 8 kn (full scale, h/T = 1.2) on the
# full-scale folding line. The host's ship: a Nomoto model with K = 0.01012 1/s, T = 26.73 s,
# identified (ftsim identify) on a 10/10 zigzag of ftsim's Q-Flex at 8 kn in 14.4 m of water.
"$tmp/embed/embed" config/autopilots/qflex_track_folding_thesis_adaptive_pid.xml \
  config/ships/qflex_lng 0.01012 26.73 4.1156 0.957 50 0.1 25
# VOLG_BAAN on the model-scale folding line, KVLCC2 L7 at 0.6086 m/s: Nomoto K, T scaled (K ~ U,
# T ~ 1/U) from the 0.349 1/s, 22.42 s identified at 1.179 m/s (the autopilot file's header);
# this program built with pkg-config.
"$tmp/embed_pc" config/autopilots/l7_volg_baan_folding.xml config/ships/kvlcc2_mmg_l7 \
  0.180 43.4 0.6086 6.107 1.27 0.02 0.634
