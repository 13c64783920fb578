#!/usr/bin/env bash
# Everything scripts/setup-deps.sh installs, plus the tools only CI and the
# reliability checks need (docs/reliability.md): clang with its sanitizer and
# libFuzzer runtimes (and libomp, already a build dependency, for the TSan
# build), the real readers of the outputs — VTK's Python module and LAMMPS —
# strace for the crash harness, Slurm with munge for the job-array test
# on a one-node cluster (tests/slurm/slurm_sweep_test.sh), and what LAMMPS
# with the project's styles is built with (scripts/lammps/build-lammps.sh:
# Debian's source package, Open MPI).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup-deps.sh \
  clang-14 libclang-rt-14-dev libomp-14-dev \
  python3-vtk9 python3-numpy \
  lammps \
  slurm-wlm munge \
  dpkg-dev libopenmpi-dev openmpi-bin \
  strace python3  # the crash and full-disk injection harness (scripts/crash-harness.py)
