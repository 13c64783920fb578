#!/usr/bin/env bash
# Read an impactdem LAMMPS data file with LAMMPS itself (Debian's lammps:
# read_data, then run 0 with the granular pair style of docs/performance.md,
# "Machine and build")
# and check the atom count and the periodic box against the scene's own
# values. usage: check_lammps.sh DATA GRAINS LX LY    exit 0 ok, 1 mismatch, 77 no LAMMPS
set -euo pipefail
data=$(readlink -f "$1"); grains=$2; lx=$3; ly=$4
if ! command -v lmp >/dev/null; then
  echo "SKIP: LAMMPS (lmp) is not installed; scripts/setup-deps.sh installs Debian's lammps"
  exit 77
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cat > "$work/in.check" <<LMP
units           si
atom_style      sphere
atom_modify     map array
boundary        p p f
comm_modify     vel yes
read_data       $data
neighbor        0.0002 bin
pair_style      gran/hooke/history 1000.0 1000.0 20000.0 10000.0 0.1 1
pair_coeff      * *
timestep        5e-6
run             0
variable        n equal atoms
variable        bx equal lx
variable        by equal ly
print           "CHECK atoms \${n} lx \${bx} ly \${by}"
LMP
(cd "$work" && lmp -in in.check -log none -nocite -screen "$work/screen.txt") || { cat "$work/screen.txt"; exit 1; }
line=$(grep "^CHECK atoms" "$work/screen.txt") || { cat "$work/screen.txt"; exit 1; }
echo "LAMMPS read: $line"
read -r _ _ n _ bx _ by <<<"$line"
ok=1
[ "$n" = "$grains" ] || { echo "atom count $n, expected $grains"; ok=0; }
# the box to 1e-9 relative (LAMMPS prints %g-like: compare numerically)
awk -v a="$bx" -v b="$lx" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-9 * b) }' || { echo "lx $bx, expected $lx"; ok=0; }
awk -v a="$by" -v b="$ly" 'BEGIN { d = a - b; if (d < 0) d = -d; exit !(d <= 1e-9 * b) }' || { echo "ly $by, expected $ly"; ok=0; }
[ $ok = 1 ] && echo "ok: LAMMPS read $n atoms in a $bx x $by m periodic box"
[ $ok = 1 ]
