#!/usr/bin/env bash
# `make bench-peers`: cdrheo side by side with two peers, in one run, on this machine
# (not part of `make test`). The peer set-ups are in bench/peers/ (README.md there).
#  1. Solver: Siconos 4.4 fc2d NSGS against cdrheo's NLGS on the same contact
#     problems (settled piles of 400 and 2500 disks, generated here by
#     bench/peers/siconos/fc2d_siconos), at the full natural-map error Siconos
#     reached -> bench/results/peers_siconos.txt
#  2. Whole simulation: LAMMPS soft disks (kappa ~ 1e3, 1e4, 1e5, 1e6; driven by
#     bench/peers/lammps/sheared_disks.py) against cdrheo on simple shear,
#     N = 2500, nu = 0.80, mu = 0 -> bench/results/peers_lammps.txt
# Everything runs on one core per program; CPU seconds are recorded beside wall
# seconds because the machine may be shared.
# Usage: bench/peers.sh BUILD_DIR [PEERS_DIR]
#   BUILD_DIR holds cdrheo's peer_fc2d_cdrheo and shear_bench; PEERS_DIR (default
#   bench/peers) the peer set-ups. PEERS_PARTS="siconos lammps" selects parts.
# Scratch: BUILD_DIR/peers_run (PEERS_WORK overrides). The Siconos driver is rebuilt
# and the pile problems regenerated only when their sources are newer.
# Results: bench/results (PEERS_RESULTS overrides).
set -euo pipefail
build=$(cd "${1:?build dir}" && pwd)
top=$(cd "$(dirname "$0")/.." && pwd)
peers=$(cd "${2:-$top/bench/peers}" && pwd)
work=${PEERS_WORK:-$build/peers_run}
res=${PEERS_RESULTS:-$top/bench/results}
mkdir -p "$work" "$res"
work=$(cd "$work" && pwd)
export OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1

# Strains of the LAMMPS runs (transient, then averaged; kappa 1e6 costs 3x kappa 1e5
# per strain, so it averages less) and of the cdrheo runs.
LMP_TRANSIENT=${LMP_TRANSIENT:-1}
LMP_MEASURE=${LMP_MEASURE:-20}
LMP_MEASURE_STIFFEST=${LMP_MEASURE_STIFFEST:-8}
CD_STRAIN=${CD_STRAIN:-22}
CD_AVG_FROM=${CD_AVG_FROM:-2}
# cdrheo settings dt*gamma_dot:tolerance compared with LAMMPS (default 1e-3:1e-4).
CD_POINTS=${CD_POINTS:-"1e-3:1e-4 1e-3:1e-3 2e-3:1e-3 3e-3:1e-4 5e-3:1e-3"}
# Seed of the pile problems and of the LAMMPS start.
PEERS_SEED=${PEERS_SEED:-12345}

PEERS_PARTS=${PEERS_PARTS:-"siconos lammps"}
part() { case " $PEERS_PARTS " in *" $1 "*) return 0 ;; *) return 1 ;; esac; }

machine() {
  echo "# machine: $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'), $(getconf _NPROCESSORS_ONLN) cores, $(uname -srm)"
  echo "# date: $(date -u '+%Y-%m-%d %H:%M UTC'), load average at start: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo "# code: $(git -C "$top" describe --always --dirty 2>/dev/null || echo unknown)"
}

# ---------------------------------------------------------------- Siconos
if part siconos; then
sic="$work/siconos"
mkdir -p "$sic"
cd "$sic"
if [ ! -x fc2d_siconos ] || [ "$peers/siconos/fc2d_siconos.cpp" -nt fc2d_siconos ]; then
  g++ -O2 -std=c++17 -Wall -Wextra -I/usr/include/siconos -I/usr/include/siconos/numerics \
    "$peers/siconos/fc2d_siconos.cpp" -o fc2d_siconos -lsiconos_numerics
fi
for n in 400 2500; do  # ~5 s and ~1 min
  if [ ! -s "disks$n.txt" ] || [ fc2d_siconos -nt "disks$n.txt" ]; then
    ./fc2d_siconos pile "disks$n.txt" "$n" "$PEERS_SEED" 0.5
  fi
done
out="$res/peers_siconos.txt"
{
  machine
  echo "# Siconos $(dpkg-query -W -f='${Version}' libsiconos-numerics-dev) fc2d NSGS (SBM storage, cold start) against"
  echo "# cdrheo NLGS (contact/nlgs via bench/fc2d/fc2d_system), both one thread, same contact order."
  echo "# Problems: settled piles made by 'fc2d_siconos pile disksN.txt N $PEERS_SEED 0.5' (bench/peers/README.md):"
  for n in 400 2500; do
    echo "#   disks$n: $(sed -n 's/^contacts //p' "disks$n.txt") contacts, md5 $(md5sum < "disks$n.txt" | cut -c1-12)"
  done
  echo "# Error: Siconos' full natural-map error (contact/natural_map_error); cdrheo runs the"
  echo "# fewest sweeps that reach Siconos' error (calibrated, then timed without error checks),"
  echo "# and (own rule) its own stopping rule at the largest tolerance 10^(-k/2) that reaches it."
  echo "# relax 1 = plain Gauss-Seidel (Siconos' algorithm), 1.5 = cdrheo's default over-relaxation."
  echo "# ns_per_update = CPU s / (sweeps * contacts). du: difference of the contact velocities u"
  echo "# from Siconos' solution on the scale of q (max over max|q|, 2-norm over |q|); dv: the same"
  echo "# for the body velocities (vx, vy, R w) on the scale of the free velocities."
  echo "# label = problem:tol:info (info 1 = Siconos stopped at its iteration cap)."
} > "$out"
solve_case() {  # problem mus tols
  local prob=$1 mus=$2 tols=$3
  local log="siconos_${prob}_mu${mus}_tol${tols}.log"
  mkdir -p "sol_$prob"
  ./fc2d_siconos solve "$prob.txt" "sol_$prob" "$mus" "$tols" 200000 | tee "$log"
  # row: mu tol nc iterations wall_s cpu_s info solver_error error | audit... | solution
  grep -v '^#' "$log" | while read -r mu tol nc iters wall cpu info solver_err err rest; do
    for relax in 1 1.5; do
      hdr=--header
      grep -q '^# label' "$out" && hdr=
      "$build/peer_fc2d_cdrheo" $hdr --problem "$prob.txt" --mu "$mu" --target-error "$err" \
        --relax "$relax" --repeats 3 --label "$prob:$tol:info$info" \
        --siconos-solution "${rest##* }" \
        --siconos-sweeps "$iters" --siconos-seconds "$wall" --siconos-cpu "$cpu" >> "$out"
    done
  done
}
# Siconos at mu = 0 needs 20x to 40x more sweeps for 1e-6 than for 1e-4 on 400 disks
# (and may hit its cap at 1e-8); on 2500 disks mu = 0 stays at 1e-4 to keep the run short.
solve_case disks400 0.4 1e-4,1e-6,1e-8
solve_case disks400 0 1e-4,1e-6
solve_case disks2500 0.4 1e-4,1e-6
solve_case disks2500 0 1e-4
echo "# load average at end: $(cut -d' ' -f1-3 /proc/loadavg)" >> "$out"
cat "$out"
fi

# ---------------------------------------------------------------- LAMMPS
if part lammps; then
lw="$work/lammps"
rm -rf "$lw"
drive() { python3 "$peers/lammps/sheared_disks.py" "$@"; }
drive init "$lw" --disks 2500 --nu 0.80 --nu-start 0.45 --seed "$PEERS_SEED"
drive prep "$lw" --kn 1.61e5 --squeeze-time 2 --shear-strain 2
for kn in 1.61e5 1.61e6 1.61e7 1.61e8; do  # kappa = kn / (p d) ~ 1e3, 1e4, 1e5, 1e6
  measure=$LMP_MEASURE
  [ "$kn" = 1.61e8 ] && measure=$LMP_MEASURE_STIFFEST
  drive measure "$lw" --kn "$kn" --transient "$LMP_TRANSIENT" --strain "$measure"
done
drive report "$lw" --json "$lw/report.json" | tee "$lw/report.txt"

# ---------------------------------------------------------------- cdrheo, same cell
cd "$work"
rm -rf cdrheo && mkdir -p cdrheo
for point in $CD_POINTS; do
  ds=${point%:*} tol=${point#*:}
  mkdir -p "cdrheo/$point"
  /usr/bin/time -f '%e %U %S' -o "cdrheo/$point/time" "$build/shear_bench" --preset paper --mu 0 --nu 0.8 \
    --N 2500 --strain "$CD_STRAIN" --avg-from "$CD_AVG_FROM" --dstrain "$ds" --tol "$tol" --threads 1 --quiet \
    --out "cdrheo/$point"
done
{
  machine
  python3 "$peers/lammps_vs_cdrheo.py" "$lw/report.json" "$work/cdrheo" "$CD_STRAIN" $CD_POINTS
  echo "# load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$res/peers_lammps.txt"
cat "$res/peers_lammps.txt"
fi
echo "bench-peers: results in $res/peers_siconos.txt and $res/peers_lammps.txt"
