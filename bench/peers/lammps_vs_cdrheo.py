#!/usr/bin/env python3
"""Table for `make bench-peers`, part 2: LAMMPS soft disks against cdrheo on simple
shear, N = 2500, nu = 0.80, mu = 0 (bench/peers.sh runs both, then calls this).

usage: lammps_vs_cdrheo.py REPORT_JSON CDRHEO_DIR CD_STRAIN POINT...
REPORT_JSON is `sheared_disks.py report --json` of the LAMMPS runs; CDRHEO_DIR/<dt:tol>/
holds shear_bench.txt and time (/usr/bin/time '%e %U %S' of shear_bench). Costs per
unit strain: whole process (LAMMPS: restart, transient and average; cdrheo: packing
from scratch, transient and average) and the steady loop alone (LAMMPS: its
measurement loop; cdrheo: shear_bench's wall time without the packing). Accuracy
against cdrheo's reference run (below); LAMMPS' T is per degree of freedom, so 2T is
compared with cdrheo's T."""
import json
import math
import os
import sys

# cdrheo reference at N = 2500, nu = 0.8, mu = 0 (smallest dt, tightest tolerance of the
# issue-6 work-precision study, as given with the task): mean and standard error.
REF = {"p": (117.3, 2.9), "sp": (0.3001, 0.0018)}


def process_times(path):
    wall, user, system = map(float, open(path).read().split()[-3:])
    return wall, user + system


def deviation(key, mean, err):
    ref, rerr = REF[key]
    return 100 * (mean - ref) / ref, (mean - ref) / math.hypot(err, rerr)


def main():
    report, cw, cd_strain = sys.argv[1], sys.argv[2], float(sys.argv[3])
    points = sys.argv[4:]
    rows = []  # (code, setting, strain, wall/strain, cpu/strain, loop wall/strain, loop cpu/strain, p, pe, sp, spe, 2T, ovl)
    for r in json.load(open(report)):
        strain = r["transient_strain"] + r["measured_strain"]
        rows.append(("lammps", "kappa=%.2g" % r["kappa"], strain, r["process_wall"] / strain,
                     r["process_cpu"] / strain, r["loop_wall_per_strain"], r["loop_cpu_per_strain"],
                     r["p"], r["p_err"], r["sigma_over_p"], r["sigma_over_p_err"], 2 * r["T"], r["overlap_over_d"]))
    for pt in points:
        d = os.path.join(cw, pt)
        last = [l for l in open(os.path.join(d, "shear_bench.txt")) if not l.startswith("#")][-1].split()
        wall, cpu = process_times(os.path.join(d, "time"))
        dt, tol = pt.split(":")
        rows.append(("cdrheo", "dt=%s,tol=%s%s" % (dt, tol, "" if last[15] == "1" else ",UNTRUSTED"),
                     cd_strain, wall / cd_strain, cpu / cd_strain, float(last[8]), float("nan"), float(last[16]),
                     float(last[17]), float(last[18]), float(last[19]), float(last[20]), float(last[12])))

    print("# LAMMPS (Debian lammps, gran/hooke, e_n = 0.1, dt = t_c/50) and cdrheo (shear_bench, relax 1.5), one core each,")
    print("# simple shear N = 2500, nu = 0.80, mu = 0, gamma_dot = 1. Reference (cdrheo): p/gd2 %.1f +- %.1f, sigma/p %.4f +- %.4f."
          % (REF["p"] + REF["sp"]))
    print("# strain: whole run; *_per_strain: whole process / strain; loop_*: steady loop alone (LAMMPS measurement loop;")
    print("# cdrheo without the packing; cdrheo's loop CPU is not measured). dev: (value - ref)/ref in %, and in combined")
    print("# standard errors (z). 2T/gd2: LAMMPS' T doubled (per dof). mean_overlap/d: LAMMPS mean overlap of contacts;")
    print("# cdrheo mean overlap over <D>.")
    print("# code setting strain wall_per_strain cpu_per_strain loop_wall_per_strain loop_cpu_per_strain p_gd2 p_err dev_p% z_p "
          "sigma_p sp_err dev_sp% z_sp 2T_gd2 mean_overlap")
    for r in rows:
        dp, zp = deviation("p", r[7], r[8])
        ds, zs = deviation("sp", r[9], r[10])
        print("%s %s %.4g %.4g %.4g %.4g %.4g %.2f %.2f %+.2f %+.2f %.4f %.4f %+.2f %+.2f %.3f %.2e"
              % (r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8], dp, zp, r[9], r[10], ds, zs, r[11], r[12]))
    print("# ratios LAMMPS / cdrheo per unit strain (whole process): wall, CPU")
    print("# lammps cdrheo wall_ratio cpu_ratio")
    for lr in (r for r in rows if r[0] == "lammps"):
        for cr in (r for r in rows if r[0] == "cdrheo"):
            print("%s %s %.2f %.2f" % (lr[1], cr[1], lr[3] / cr[3], lr[4] / cr[4]))


if __name__ == "__main__":
    main()
