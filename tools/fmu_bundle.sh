#!/usr/bin/env bash
# The binaries of ftsim's FMUs (`ftsim fmu`, docs/embedding.md): the FMU's binary, libftsim.so.0
# and every library they load beyond the base system (glibc, libstdc++, libgcc_s), copied into
# one folder whose libraries all find each other through RUNPATH $ORIGIN, so an FMU made from it
# runs where those libraries are not installed. Run by the build (target ftsim_fmu_bundle).
# Usage: tools/fmu_bundle.sh FMU_SO LIBFTSIM_SO OUT_DIR
set -euo pipefail
fmu="$1" lib="$2" out="$3"
command -v patchelf >/dev/null || { echo "fmu_bundle: patchelf is missing (tools/setup.sh)" >&2; exit 1; }
rm -rf "$out.tmp"
mkdir -p "$out.tmp"
cp -L "$fmu" "$out.tmp/ftsim_fmu.so"
cp -L "$lib" "$out.tmp/libftsim.so.0"
# ldd of the binary in the build tree: every library of the closure, resolved on this machine.
ldd "$fmu" | awk '/=>/ && $3 ~ /^\// {print $1, $3}' | while read -r name path; do
  case "$name" in
    linux-vdso*|ld-linux*|libc.so*|libm.so*|libdl.so*|librt.so*|libpthread.so*|libresolv.so*|\
    libutil.so*|libstdc++.so*|libgcc_s.so*|libftsim.so*) continue ;;
  esac
  cp -L "$path" "$out.tmp/$name"
done
for f in "$out.tmp"/*; do
  chmod u+w "$f"
  patchelf --set-rpath '$ORIGIN' "$f"
done
# The check: with only the folder's RUNPATH, every library resolves inside it or to the base.
bad=$(ldd "$out.tmp/ftsim_fmu.so" | awk '/=>/ {print $1, $3}' | grep -v " $out.tmp/" |
      grep -Ev '^(linux-vdso|ld-linux|libc\.so|libm\.so|libdl\.so|librt\.so|libpthread\.so|libresolv\.so|libutil\.so|libstdc\+\+\.so|libgcc_s\.so)' || true)
if [ -n "$bad" ]; then
  echo "fmu_bundle: resolved outside the bundle: $bad" >&2
  exit 1
fi
rm -rf "$out"
mv "$out.tmp" "$out"
