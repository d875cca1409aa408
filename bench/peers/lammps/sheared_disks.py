#!/usr/bin/env python3
"""sheared_disks.py: the LAMMPS side of `make bench-peers`, part 2.

cdrheo's simple-shear cell run as a soft-disk DEM in LAMMPS (Debian package
`lammps`, binary `lmp`, one process): 2D disks with radii uniform in
[0.525, 0.875], mass 4 R^2, I = m R^2 / 2, in a square periodic cell sheared at
gamma_dot = 1 (Lees-Edwards through `fix deform ... remap v`), linear
spring-dashpot contacts whose damping gives e_n = 0.1 for two disks of the mean
mass, time step t_c / 50. See bench/peers/README.md for the mapping onto cdrheo.

Every step works in one run directory RUN:
  init RUN     random disks at a low packing fraction (data file init.data)
  prep RUN     squeeze the cell to the target packing fraction, then shear it
               into a steady state (prep.restart)
  measure RUN  one stiffness kn: restart from prep.restart, shear a transient,
               then record block averages and overlap snapshots (RUN/kn<kn>/)
  report RUN   statistics of every measured kn: table on stdout, --json FILE

Set LMP to use another LAMMPS binary than `lmp`.
"""
import argparse
import glob
import json
import math
import os
import random
import re
import resource
import subprocess
import sys
import time

# Material and flow: cdrheo's conventions.
R_MIN, R_MAX = 0.525, 0.875
MEAN_DIAMETER = R_MIN + R_MAX          # 1.4: the length of kappa = kn / (p d) and of the overlaps
AREAL_DENSITY = 4 / math.pi            # so that m = 4 R^2
SHEAR_RATE = 1.0

# Contact law and integration.
RESTITUTION = 0.1
STEPS_PER_CONTACT = 50
SKIN = 0.3

# Sampling: block averages over strain 0.05, each block sampled about 20 times
# (never closer than 10 steps); error bars from 10 consecutive batches of blocks;
# overlaps from 11 snapshots, at the start of the average and after each tenth.
BLOCK_STRAIN = 0.05
SAMPLES_PER_BLOCK = 20
MIN_SAMPLE_STRIDE = 10
BATCHES = 10
SNAPSHOTS = 10


def mean_mass():
    """<m> = 4 <R^2> for R uniform in [R_MIN, R_MAX]."""
    mean_r2 = (R_MAX ** 3 - R_MIN ** 3) / (3 * (R_MAX - R_MIN))
    return 4 * mean_r2


def contact_law(kn):
    """gamma_n (LAMMPS' damping per unit reduced mass), contact time and step for kn."""
    reduced = mean_mass() / 2
    log_e = math.log(RESTITUTION)
    zeta = -log_e / math.sqrt(math.pi ** 2 + log_e ** 2)   # damping ratio of the pair
    omega = math.sqrt(kn / reduced)
    t_contact = math.pi / (omega * math.sqrt(1 - zeta ** 2))
    return 2 * zeta * omega, t_contact, t_contact / STEPS_PER_CONTACT


# ------------------------------------------------------------------ files

def write_json(path, obj):
    with open(path, "w") as f:
        json.dump(obj, f, indent=1, sort_keys=True)
        f.write("\n")


def read_json(path):
    with open(path) as f:
        return json.load(f)


def radii_of(data_file):
    """Atom id -> radius, from the Atoms section of a LAMMPS data file (atom_style sphere)."""
    with open(data_file) as f:
        lines = [line.split() for line in f]
    count = next(int(w[0]) for w in lines if len(w) == 2 and w[1] == "atoms")
    start = next(n for n, w in enumerate(lines) if w and w[0] == "Atoms") + 1
    rows = [w for w in lines[start:] if w][:count]
    radii = {int(w[0]): 0.5 * float(w[2]) for w in rows}
    if len(radii) != count:
        sys.exit("%s: expected %d atoms" % (data_file, count))
    return radii


# ------------------------------------------------------------------ init

def scatter(radii, side, rng):
    """Random non-overlapping centres in a periodic square of the given side, in
    the order of `radii` (random sequential addition on a grid of buckets)."""
    buckets = max(1, int(side / (2 * R_MAX)))
    width = side / buckets
    grid = {}
    centres = []
    for n, r in enumerate(radii):
        for _ in range(200000):
            x, y = rng.random() * side, rng.random() * side
            bx, by = int(x / width) % buckets, int(y / width) % buckets
            if all(not overlaps(x, y, r, centres[m], radii[m], side)
                   for ix in (-1, 0, 1) for iy in (-1, 0, 1)
                   for m in grid.get(((bx + ix) % buckets, (by + iy) % buckets), ())):
                grid.setdefault((bx, by), []).append(n)
                centres.append((x, y))
                break
        else:
            sys.exit("init: no room for disk %d of %d" % (n + 1, len(radii)))
    return centres


def overlaps(x, y, r, centre, r2, side):
    dx = (x - centre[0] + side / 2) % side - side / 2
    dy = (y - centre[1] + side / 2) % side - side / 2
    return dx * dx + dy * dy < (r + r2) ** 2


def cmd_init(a):
    rng = random.Random(a.seed)
    radii = [R_MIN + (R_MAX - R_MIN) * rng.random() for _ in range(a.disks)]
    radii.sort(reverse=True)                      # the large ones while there is room
    area = sum(math.pi * r * r for r in radii)
    side_start, side = math.sqrt(area / a.nu_start), math.sqrt(area / a.nu)
    centres = scatter(radii, side_start, rng)
    ids = list(range(1, a.disks + 1))
    rng.shuffle(ids)                              # no link between atom id and size
    os.makedirs(a.run, exist_ok=True)
    half = side_start / 2
    with open(os.path.join(a.run, "init.data"), "w") as f:
        f.write("cdrheo peer: %d disks at packing fraction %g (seed %d), to be squeezed to %g\n\n"
                % (a.disks, a.nu_start, a.seed, a.nu))
        f.write("%d atoms\n1 atom types\n\n" % a.disks)
        f.write("%r %r xlo xhi\n%r %r ylo yhi\n-0.5 0.5 zlo zhi\n0 0 0 xy xz yz\n\n" % (-half, half, -half, half))
        f.write("Atoms # sphere: id type diameter density x y z (the mass is set in LAMMPS)\n\n")
        for atom, r, (x, y) in sorted(zip(ids, radii, centres)):
            f.write("%d 1 %r 1 %r %r 0\n" % (atom, 2 * r, x - half, y - half))
    write_json(os.path.join(a.run, "cell.json"),
               {"disks": a.disks, "nu": a.nu, "nu_start": a.nu_start, "seed": a.seed, "side": side,
                "mean_mass": sum(4 * r * r for r in radii) / a.disks,
                "mean_diameter": 2 * sum(radii) / a.disks})
    print("init: %d disks, side %.6f -> %.6f" % (a.disks, side_start, side))


# ------------------------------------------------------------------ LAMMPS runs

def contact_commands(kn, mu):
    gamma_n, _, dt = contact_law(kn)
    # gran/hooke: Kn Kt gamma_n gamma_t mu dampflag; Kt = 2/7 Kn and gamma_t = gamma_n / 2 by NULL
    if mu == 0:
        pair = "pair_style      gran/hooke %r NULL %r NULL 0.0 0" % (kn, gamma_n)
    else:
        pair = "pair_style      gran/hooke/history %r NULL %r NULL %r 1" % (kn, gamma_n, mu)
    return """comm_modify     vel yes
neighbor        %r bin
neigh_modify    delay 0 every 1 check yes
%s
pair_coeff      * *
timestep        %r
fix             motion all nve/sphere disc
fix             plane all enforce2d
""" % (SKIN, pair, dt)


def run_lammps(directory, name, script):
    """Runs `script` in `directory` (input in.<name>, log log.<name>); returns the
    wall and CPU seconds of the process and what its log says about each run."""
    with open(os.path.join(directory, "in." + name), "w") as f:
        f.write(script)
    cmd = [os.environ.get("LMP", "lmp"), "-in", "in." + name, "-log", "log." + name, "-screen", "none", "-nocite"]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.monotonic()
    done = subprocess.run(cmd, cwd=directory, env=dict(os.environ, OMP_NUM_THREADS="1"))
    wall = time.monotonic() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if done.returncode != 0:
        sys.exit("%s failed (exit %d); see %s" % (" ".join(cmd), done.returncode,
                                                     os.path.join(directory, "log." + name)))
    log = open(os.path.join(directory, "log." + name)).read()
    loops = [{"seconds": float(s), "steps": int(n)}
             for s, n in re.findall(r"^Loop time of (\S+) on \d+ procs for (\d+) steps", log, re.M)]
    for loop, share in zip(loops, re.findall(r"^(\S+)% CPU use", log, re.M)):
        loop["cpu_share"] = float(share) / 100
    for loop, builds in zip(loops, re.findall(r"^Neighbor list builds = (\d+)", log, re.M)):
        loop["neighbour_builds"] = int(builds)
    return {"wall": wall,
            "cpu": (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime),
            "loops": loops}


def cmd_prep(a):
    cell = read_json(os.path.join(a.run, "cell.json"))
    _, _, dt = contact_law(a.kn)
    half = cell["side"] / 2
    script = """# cdrheo peer, preparation: squeeze to nu = %(nu)g, then shear into a steady state
units           lj
dimension       2
atom_style      sphere
boundary        p p p
read_data       init.data
set             group all density/disc %(density)r
%(contacts)scompute         virial all pressure NULL virial
thermo_style    custom step time lx ly xy c_virial[1] c_virial[2] c_virial[4] ke
thermo_modify   norm no flush yes
thermo          2000
variable        mass equal mass(all)
print           "total mass ${mass}"
fix             squeeze all deform 1 x final %(lo)r %(hi)r y final %(lo)r %(hi)r remap x
run             %(squeeze)d
unfix           squeeze
variable        profile atom %(rate)r*y
velocity        all set v_profile 0.0 0.0 units box
fix             shear all deform 1 xy erate %(rate)r remap v flip yes
run             %(shear)d
write_restart   prep.restart
""" % {"nu": cell["nu"], "density": AREAL_DENSITY, "contacts": contact_commands(a.kn, a.mu), "lo": -half,
       "hi": half, "rate": SHEAR_RATE, "squeeze": int(a.squeeze_time / dt),
       "shear": int(a.shear_strain / SHEAR_RATE / dt)}
    info = run_lammps(a.run, "prep", script)
    info.update(kn=a.kn, mu=a.mu, dt=dt)
    write_json(os.path.join(a.run, "prep.json"), info)
    print("prep: kn %g, dt %.6g, %.1f s wall, %.1f s CPU" % (a.kn, dt, info["wall"], info["cpu"]))


def label(kn):
    return "kn%.3g" % kn


def cmd_measure(a):
    gamma_n, t_contact, dt = contact_law(a.kn)
    steps_per_strain = 1 / (SHEAR_RATE * dt)
    block = int(round(BLOCK_STRAIN * steps_per_strain))
    stride = max(MIN_SAMPLE_STRIDE, int(round(block / SAMPLES_PER_BLOCK)))
    samples = max(1, block // stride)
    block = stride * samples
    steps = int(round(a.strain * steps_per_strain)) // block * block
    if steps < BATCHES * block:
        sys.exit("measure: strain %g holds fewer than %d blocks" % (a.strain, BATCHES))
    out = os.path.join(a.run, label(a.kn))
    os.makedirs(out, exist_ok=True)
    script = """# cdrheo peer, measurement at kn = %(kn)r: transient strain %(transient)g, then average over strain %(strain)g
units           lj
dimension       2
atom_style      sphere
read_restart    ../prep.restart
%(contacts)sfix             shear all deform 1 xy erate %(rate)r remap v flip yes
reset_timestep  0
# Observables. du = vx - gamma_dot y is the velocity relative to the imposed
# profile (the cell is centred on y = 0); the kinetic stress uses the
# mass-weighted fluctuations about the mean of (du, vy), T the unweighted
# per-disk ones per degree of freedom: T = (var du + var vy) / 2.
compute         virial all pressure NULL virial
variable        du atom vx-%(rate)r*y
variable        du2 atom v_du*v_du
variable        dv2 atom vy*vy
variable        mdu atom mass*v_du
variable        mdv atom mass*vy
variable        mdu2 atom mass*v_du*v_du
variable        mdv2 atom mass*vy*vy
variable        mdudv atom mass*v_du*vy
compute         sum all reduce sum v_du vy v_du2 v_dv2 v_mdu v_mdv v_mdu2 v_mdv2 v_mdudv
variable        mtot equal mass(all)
variable        ntot equal count(all)
variable        area equal lx*ly
variable        kxx equal (c_sum[7]-c_sum[5]*c_sum[5]/v_mtot)/v_area
variable        kyy equal (c_sum[8]-c_sum[6]*c_sum[6]/v_mtot)/v_area
variable        kxy equal (c_sum[9]-c_sum[5]*c_sum[6]/v_mtot)/v_area
variable        pkin equal 0.5*(v_kxx+v_kyy)
variable        p equal 0.5*(c_virial[1]+c_virial[2])+v_pkin
variable        sigma equal -(c_virial[4]+v_kxy)
variable        T equal 0.5*((c_sum[3]-c_sum[1]*c_sum[1]/v_ntot)+(c_sum[4]-c_sum[2]*c_sum[2]/v_ntot))/v_ntot
thermo_style    custom step time xy v_p v_sigma v_T
thermo_modify   norm no flush yes
thermo          %(thermo)d
run             %(transient_steps)d
reset_timestep  0
fix             blocks all ave/time %(stride)d %(samples)d %(block)d v_p v_sigma v_T v_pkin file blocks.dat
compute         distance all pair/local dist
compute         pair all property/local patom1 patom2
dump            snapshots all local %(snapshot)d pairs.dump c_pair[1] c_pair[2] c_distance
run             %(steps)d
""" % {"kn": a.kn, "transient": a.transient, "strain": a.strain, "contacts": contact_commands(a.kn, a.mu),
       "rate": SHEAR_RATE, "thermo": 10 * block, "transient_steps": int(a.transient * steps_per_strain),
       "stride": stride, "samples": samples, "block": block, "snapshot": steps // SNAPSHOTS, "steps": steps}
    info = run_lammps(out, "measure", script)
    info.update(kn=a.kn, mu=a.mu, gamma_n=gamma_n, t_contact=t_contact, dt=dt, block_steps=block,
                transient_strain=a.transient, measured_strain=steps * dt * SHEAR_RATE)
    write_json(os.path.join(out, "measure.json"), info)
    print("measure: kn %g, dt %.6g, %d steps per strain, %.1f s wall, %.1f s CPU"
          % (a.kn, dt, round(steps_per_strain), info["wall"], info["cpu"]))


# ------------------------------------------------------------------ report

def mean(x):
    return sum(x) / len(x)


def std_error(x):
    m = mean(x)
    return math.sqrt(sum((v - m) ** 2 for v in x) / (len(x) - 1) / len(x))


def batches(x):
    n = len(x) // BATCHES
    return [mean(x[i * n:(i + 1) * n]) for i in range(BATCHES)]


def block_table(path):
    rows = [list(map(float, line.split())) for line in open(path) if line.strip() and not line.startswith("#")]
    return {key: [r[i] for r in rows] for i, key in enumerate(("step", "p", "sigma", "T", "pkin"))}


def overlap_statistics(path, radii):
    """Mean overlap over <d> of the touching pairs, and the mean contacts per disk.
    `path` is a LAMMPS local dump of (id, id, centre distance) rows."""
    total, touching, snapshots, in_rows = 0.0, 0, 0, False
    with open(path) as f:
        for line in f:
            if line.startswith("ITEM:"):
                in_rows = line.startswith("ITEM: ENTRIES")
                snapshots += line.startswith("ITEM: TIMESTEP")
            elif in_rows:
                i, j, dist = line.split()
                overlap = radii[int(i)] + radii[int(j)] - float(dist)
                if overlap > 0:
                    total += overlap
                    touching += 1
    return total / touching / MEAN_DIAMETER, 2 * touching / (snapshots * len(radii))


def analyse(run, directory):
    info = read_json(os.path.join(directory, "measure.json"))
    b = block_table(os.path.join(directory, "blocks.dat"))
    p_b, s_b, t_b = batches(b["p"]), batches(b["sigma"]), batches(b["T"])
    p = mean(b["p"])
    overlap, z = overlap_statistics(os.path.join(directory, "pairs.dump"), radii_of(os.path.join(run, "init.data")))
    transient, measured = info["loops"][-2], info["loops"][-1]
    dt = info["dt"]

    def per_strain(value, loop):
        return value / (loop["steps"] * dt * SHEAR_RATE) if loop["steps"] else float("nan")

    return {"kn": info["kn"], "dt": dt, "steps_per_strain": 1 / (SHEAR_RATE * dt),
            "transient_strain": info["transient_strain"], "measured_strain": info["measured_strain"],
            "blocks": len(b["p"]),
            "p": p, "p_err": std_error(p_b),
            "sigma_over_p": mean(b["sigma"]) / p, "sigma_over_p_err": std_error([s / q for s, q in zip(s_b, p_b)]),
            "T": mean(b["T"]), "T_err": std_error(t_b),
            "pkin_over_p": mean(b["pkin"]) / p,
            "kappa": info["kn"] / (p * MEAN_DIAMETER),
            "overlap_over_d": overlap, "z": z,
            "transient_wall_per_strain": per_strain(transient["seconds"], transient),
            "loop_wall_per_strain": per_strain(measured["seconds"], measured),
            "loop_cpu_per_strain": per_strain(measured["seconds"] * measured.get("cpu_share", float("nan")), measured),
            "neighbour_builds_per_strain": per_strain(measured.get("neighbour_builds", 0), measured),
            "process_wall": info["wall"], "process_cpu": info["cpu"]}


def cmd_report(a):
    found = [os.path.dirname(f) for f in glob.glob(os.path.join(a.run, "kn*", "measure.json"))]
    results = sorted((analyse(a.run, d) for d in found), key=lambda r: r["kn"])
    if not results:
        sys.exit("report: nothing measured in %s" % a.run)
    if a.json:
        write_json(a.json, results)
    print("# LAMMPS soft disks, simple shear gamma_dot = %g: block averages (strain %g) over the measured strain,"
          % (SHEAR_RATE, BLOCK_STRAIN))
    print("# +-: standard errors from %d batches. T per degree of freedom; overlap/d and z (contacts per disk)"
          % BATCHES)
    print("# over %d snapshots; wall s per unit strain of the transient and measurement loops." % (SNAPSHOTS + 1))
    print("# kn dt steps/strain strain p +- sigma/p +- T +- pkin/p kappa overlap/d z wall/strain(transient|measure)"
          " neighbour_builds/strain")
    for r in results:
        print("%.3g %.4g %.0f %.1f %.4g %.2g %.4f %.4f %.4g %.2g %.3g %.0f %.2e %.3f %.3f | %.3f %.0f"
              % (r["kn"], r["dt"], r["steps_per_strain"], r["measured_strain"], r["p"], r["p_err"],
                 r["sigma_over_p"], r["sigma_over_p_err"], r["T"], r["T_err"], r["pkin_over_p"], r["kappa"],
                 r["overlap_over_d"], r["z"], r["transient_wall_per_strain"], r["loop_wall_per_strain"],
                 r["neighbour_builds_per_strain"]))


# ------------------------------------------------------------------ command line

def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="step", required=True)
    s = sub.add_parser("init", help="random disks in a loose periodic square")
    s.add_argument("run")
    s.add_argument("--disks", type=int, default=2500)
    s.add_argument("--nu", type=float, default=0.80, help="target packing fraction")
    s.add_argument("--nu-start", type=float, default=0.45, help="packing fraction of the random start")
    s.add_argument("--seed", type=int, default=12345)
    s.set_defaults(func=cmd_init)
    s = sub.add_parser("prep", help="squeeze to the target packing fraction, shear to a steady state")
    s.add_argument("run")
    s.add_argument("--kn", type=float, required=True, help="normal stiffness of the preparation")
    s.add_argument("--mu", type=float, default=0.0)
    s.add_argument("--squeeze-time", type=float, default=2.0, help="time of the affine squeeze")
    s.add_argument("--shear-strain", type=float, default=2.0)
    s.set_defaults(func=cmd_prep)
    s = sub.add_parser("measure", help="one stiffness: transient, then averages")
    s.add_argument("run")
    s.add_argument("--kn", type=float, required=True)
    s.add_argument("--mu", type=float, default=0.0)
    s.add_argument("--transient", type=float, default=1.0, help="strain before averaging")
    s.add_argument("--strain", type=float, default=20.0, help="strain averaged over")
    s.set_defaults(func=cmd_measure)
    s = sub.add_parser("report", help="statistics of the measured stiffnesses")
    s.add_argument("run")
    s.add_argument("--json", help="also write the results to this file")
    s.set_defaults(func=cmd_report)
    a = ap.parse_args()
    a.func(a)


if __name__ == "__main__":
    main()
