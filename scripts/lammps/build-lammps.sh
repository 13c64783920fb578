#!/bin/bash
# LAMMPS from Debian's source package with the project's styles (lammps/src:
# pair impactdem/paper, fix wall/impactdem/paper) and MPI (docs/lammps.md).
# Debian's liblammps-dev headers alone lack the neighbour-request classes a
# granular style needs, so the styles are built into LAMMPS itself.
#
# usage: scripts/lammps/build-lammps.sh WORK_DIR [JOBS]
#   → WORK_DIR/build/lmp, printed on stdout (MPI, packages GRANULAR only); the source tree in
#     WORK_DIR/source, kept for the next build (only the styles recompile).
# Needs: dpkg-dev (dpkg-source), cmake, g++, libopenmpi-dev, and deb-src in
# the apt sources, which the script adds (as root) if apt-get source finds none.
set -euo pipefail
here=$(cd "$(dirname "$0")/../.." && pwd)
work=${1:?usage: build-lammps.sh WORK_DIR [JOBS]}
jobs=${2:-$(nproc)}
mkdir -p "$work"
work=$(cd "$work" && pwd)

fetch_source() {
  cd "$work"
  if ! apt-get source --download-only lammps >/dev/null 2>&1; then
    # Debian 12's default sources list names the binary archives only
    if [ "$(id -u)" != 0 ]; then
      echo "build-lammps: apt-get source lammps found no source package; add deb-src lines (as root)" >&2
      exit 1
    fi
    sed 's/^Types: deb$/Types: deb-src/' /etc/apt/sources.list.d/debian.sources \
      > /etc/apt/sources.list.d/impactdem-deb-src.sources
    apt-get update -qq
    apt-get source --download-only lammps >/dev/null
  fi
  rm -rf source
  dpkg-source --no-check -x lammps_*.dsc source >/dev/null   # Debian's tree, its patches applied
}

[ -d "$work/source/cmake" ] || fetch_source

# the project's styles into LAMMPS's src/ (its CMake finds every style there)
for f in "$here"/lammps/src/*.h "$here"/lammps/src/*.cpp; do
  cmp -s "$f" "$work/source/src/$(basename "$f")" || cp "$f" "$work/source/src/"
done

launcher=()
command -v ccache >/dev/null && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$work/source/cmake" -B "$work/build" -DCMAKE_BUILD_TYPE=Release -DBUILD_MPI=yes -DBUILD_OMP=no \
  -DPKG_GRANULAR=yes -DWITH_JPEG=no -DWITH_PNG=no -DWITH_FFMPEG=no -DWITH_GZIP=no "${launcher[@]}" >/dev/null
cmake --build "$work/build" --target lmp -j "$jobs" >&2   # the build's lines on stderr, the path alone on stdout
"$work/build/lmp" -h > "$work/lmp-help.txt"
grep -q "impactdem/paper" "$work/lmp-help.txt" || { echo "build-lammps: lmp lacks pair impactdem/paper" >&2; exit 1; }
echo "$work/build/lmp"
