#!/usr/bin/env bash
# `make bench-peers`: cdrheo side by side with two peers, in one run, on this machine
# (not part of `make test`). Set-ups vendored in bench/peers/ (origin: bench/peers/README.md).
#  1. Solver: Siconos 4.4 fc2d NSGS against cdrheo's NLGS on the same contact
#     problems (disks400.txt and a generated 2500-disk one), at the full natural-map
#     error Siconos reached -> bench/results/peers_siconos.txt
#  2. Whole simulation: LAMMPS soft disks (kappa ~ 1e3, 1e4, 1e5) against cdrheo
#     on simple shear, N = 2500, nu = 0.80, mu = 0 -> bench/results/peers_lammps.txt
# Everything runs on one core per program; CPU seconds are recorded beside wall
# seconds because the machine may be shared.
# Usage: bench/peers.sh BUILD_DIR [PEERS_DIR]   (PEERS_PARTS="siconos lammps" selects parts)
# Scratch: BUILD_DIR/peers_run (the generated 2500-disk problem is kept there
# and reused by the next run if present).
set -euo pipefail
build=$(cd "${1:?build dir}" && pwd)
top=$(cd "$(dirname "$0")/.." && pwd)
peers=$(cd "${2:-$top/bench/peers}" && pwd)
work="$build/peers_run"
res="$top/bench/results"
mkdir -p "$work" "$res"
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
sh "$peers/siconos/build.sh"
cp "$peers/siconos/problems/disks400.txt" .
[ -s disks2500.txt ] || ./peer_fc2d gen disks2500.txt 2500 12345 0.5
out="$res/peers_siconos.txt"
{
  machine
  echo "# Siconos $(dpkg-query -W -f='${Version}' libsiconos-numerics-dev) fc2d NSGS (SBM storage, cold start) against"
  echo "# cdrheo NLGS (contact/nlgs via contact/fc2d_system), both one thread, same contact order."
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
  ./peer_fc2d solve "$prob.txt" 200000 0 "sol_$prob" sbm "$mus" "$tols" | tee "$log"
  grep '^sbm' "$log" | while read -r store mu tol nc iters secs info serr ferr rest; do
    cpu=$(echo "$rest" | sed 's/.*cpu=//')
    for relax in 1 1.5; do
      hdr=--header
      grep -q '^# label' "$out" && hdr=
      "$build/peer_fc2d_cdrheo" $hdr --problem "$prob.txt" --mu "$mu" --target-error "$ferr" \
        --relax "$relax" --repeats 3 --label "$prob:$tol:info$info" \
        --siconos-solution "sol_$prob/sol_sbm_mu${mu}_tol${tol}.txt" \
        --siconos-sweeps "$iters" --siconos-seconds "$secs" --siconos-cpu "$cpu" >> "$out"
    done
  done
}
# Siconos at mu = 0 needs 18x more sweeps for 1e-6 than for 1e-4 on 400 disks (and hits
# its cap at 1e-8); on 2500 disks mu = 0 stays at 1e-4 to keep the run short.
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
mkdir -p "$lw/runs"
cd "$lw"
cp "$peers"/lammps/*.py "$peers"/lammps/*.in .
python3 gen.py 2500 0.80 0.45 12345 init_N2500_nu0.80.data
timed() {  # name command...: wall, user, sys seconds of the command and its children
  local name=$1
  shift
  /usr/bin/time -f '%e %U %S' -o "$name.time" "$@"
}
timed prep python3 run.py prep 2500 0.80 0 1.61e5 2 2
tags=()
for kn in 1.61e5 1.61e6 1.61e7 1.61e8; do  # kappa = kn / (p d) ~ 1e3, 1e4, 1e5, 1e6
  measure=$LMP_MEASURE
  [ "$kn" = 1.61e8 ] && measure=$LMP_MEASURE_STIFFEST
  timed "meas_$kn" python3 run.py meas 2500 0.80 0 "$kn" "$LMP_TRANSIENT" "$measure"
  echo "$LMP_TRANSIENT $measure" > "meas_$kn.strains"
  tags+=("N2500_nu0.80_mu0_kn$(python3 -c "print('%.3g' % $kn)")")
done
python3 analyze.py "${tags[@]}" | tee analyze.txt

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
  python3 "$top/bench/peers/lammps_vs_cdrheo.py" "$lw" "$work/cdrheo" "$CD_STRAIN" $CD_POINTS
  echo "# load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
} > "$res/peers_lammps.txt"
cat "$res/peers_lammps.txt"
fi
echo "bench-peers: results in $res/peers_siconos.txt and $res/peers_lammps.txt"
