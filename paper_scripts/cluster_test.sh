#!/usr/bin/env bash
# `make cluster-test`: the cluster path of docs/running.md (Clusters), run for
# real on a one-node Slurm of this machine, and checked against a plain local
# run. Not part of `make test`: it installs Slurm and starts daemons (root).
#   1. installs Debian's slurm-wlm and munge if missing (paper_scripts/deps.sh);
#   2. writes a single-node Slurm configuration in a scratch folder, starts
#      munged (if none runs), slurmctld and slurmd, waits for the node;
#   3. computes every point as ONE array job (one point per task, one CPU
#      each, paper_scripts/cache_points_job.sh) into a shared cache folder,
#      waits for the whole array and checks every task exited 0;
#   4. runs the figure drivers on that cache (run_figures.sh, CACHE=), and a
#      local run with its own fresh cache, and compares the two output trees
#      (compare_outputs.sh: every HDF5 file, cache file and table, provenance
#      aside);
#   5. stops what it started, whatever happened, and prints a summary.
# Usage: paper_scripts/cluster_test.sh BUILD_DIR
#   CLUSTER_TEST_DIR  scratch folder (default BUILD_DIR/cluster-test), wiped first
#   CLUSTER_TIMEOUT   seconds the array may take (default 3600)
#   JOBS              drivers at once in run_figures.sh (default 2)
#   STUDY             the study (default quick: studies/quick.toml)
set -euo pipefail


build=$(cd "${1:?usage: cluster_test.sh BUILD_DIR}" && pwd)
top=$(cd "$(dirname "$0")/.." && pwd)
# The study whose points and figures are run (STUDY: a shipped study's name
# or a study file; one place to change them).
study=${STUDY:-quick}
if [ -f "$study" ]; then study=$(realpath "$study"); SELECT=(--study "$study")
else SELECT=(--study "$top/studies/$study.toml"); fi
figures_study=${SELECT[1]}  # run_figures.sh takes the study file
work=$(realpath -m "${CLUSTER_TEST_DIR:-$build/cluster-test}")
timeout=${CLUSTER_TIMEOUT:-3600}
start=$(date +%s)

fail() { echo "cluster-test: FAILED: $*" >&2; exit 1; }
# A process is alive unless gone or a zombie (this machine's init may reap late).
alive() { [ -n "$1" ] && ps -o stat= -p "$1" 2> /dev/null | grep -qv '^Z'; }
pid_of() { cat "$1" 2> /dev/null || true; }
# Waits up to $2 seconds for process $1 to end, then TERM, then KILL.
end_process() {
  local pid=$1 t
  for t in $(seq "$2"); do alive "$pid" || return 0; sleep 1; done
  kill -TERM "$pid" 2> /dev/null || true; sleep 2
  alive "$pid" && kill -KILL "$pid" 2> /dev/null || true
}
[ "$(id -u)" -eq 0 ] || fail "run as root (installs packages, starts munged and slurmd)"

# The scratch folder is wiped so that both caches start empty; daemons of an
# earlier run that was killed before it could stop them are stopped first
# (by the pids they wrote there).
slurm=$work/slurm
for f in "$slurm/slurmctld.pid" "$slurm/slurmd.pid"; do
  pid=$(pid_of "$f"); if alive "$pid"; then kill -TERM "$pid"; end_process "$pid" 10; fi
done
if [ -e "$work" ] && [ ! -e "$work/.cluster-test" ]; then
  fail "$work exists and was not made by cluster_test.sh: not wiping it"
fi
rm -rf "$work"
mkdir -p "$slurm"/{state,spool,log} "$work/tasks"
touch "$work/.cluster-test"
log=$work/cluster_test.log
exec > >(tee -a "$log") 2>&1
echo "cluster-test: scratch folder $work (log: $log)"

# --- 5. Whatever happens from here on, stop what this script started. -----
munged_started= slurm_started= result=FAILED
summary=()
stop_slurm() {
  [ -n "$slurm_started" ] || return 0
  slurm_started=
  # Running tasks first: shutting the daemons down leaves jobs' processes.
  scancel --user="$(id -un)" 2> /dev/null || true
  for _ in $(seq 30); do [ -z "$(squeue -h -o %i 2> /dev/null)" ] && break; sleep 1; done
  scontrol shutdown > /dev/null 2>&1 || true
  end_process "$(pid_of "$slurm/slurmctld.pid")" 20
  end_process "$(pid_of "$slurm/slurmd.pid")" 20
  echo "cluster-test: slurmctld and slurmd stopped"
}
finish() {
  local rc=$?
  trap - EXIT INT TERM
  stop_slurm
  if [ -n "$munged_started" ]; then
    kill -TERM "$munged_started" 2> /dev/null || true; end_process "$munged_started" 10
    echo "cluster-test: munged stopped"
  fi
  [ "$rc" -eq 0 ] && result=PASSED
  echo "----"
  for line in "${summary[@]}"; do echo "  $line"; done
  echo "cluster-test: $result in $(( $(date +%s) - start )) s (log: $log)"
  exit "$rc"
}
trap finish EXIT
trap 'echo "cluster-test: interrupted" >&2; exit 130' INT TERM

# --- 1. Packages: Slurm and munge besides the project's own (as root). -----
# A munged that already answers before we install anything is someone
# else's: used, never stopped.
munge_ok() { command -v munge > /dev/null && munge -n 2> /dev/null | unmunge > /dev/null 2>&1; }
munge_was_up=; munge_ok && munge_was_up=1
"$top/paper_scripts/deps.sh" slurm-wlm munge
for p in munged slurmctld slurmd sbatch squeue sinfo scontrol; do
  command -v "$p" > /dev/null || fail "$p not found after installing slurm-wlm and munge"
done

# --- 2. A single-node Slurm of this host. -----------------------------------
# slurmd -C reads this machine's CPUs, sockets and memory as Slurm sees them
# (a node configured with more than it has would be drained). Everything
# talks over the loopback address; plugins that need neither cgroups (this
# is a container-like VM) nor a database; finished jobs stay visible longer
# than the array may take, so that scontrol can report every task's exit
# code at the end.
host=$(hostname -s)
node=$(slurmd -C | head -n 1)
[[ "$node" == "NodeName=$host "* ]] || fail "slurmd -C printed '$node', not NodeName=$host"
for port in 6817 6818; do
  ! (exec 3<> "/dev/tcp/127.0.0.1/$port") 2> /dev/null || fail "port $port is in use (another Slurm running here?)"
done
export SLURM_CONF=$slurm/slurm.conf  # read by the daemons and every client command
cat > "$SLURM_CONF" << EOF
ClusterName=cdrheo-test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=$((timeout + 600))
StateSaveLocation=$slurm/state
SlurmdSpoolDir=$slurm/spool
SlurmctldPidFile=$slurm/slurmctld.pid
SlurmdPidFile=$slurm/slurmd.pid
SlurmctldLogFile=$slurm/log/slurmctld.log
SlurmdLogFile=$slurm/log/slurmd.log
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
echo "cluster-test: node $node"

# munge authenticates the daemons to each other: it needs a key (the Debian
# package usually makes one) and runs as the munge user, as its init script
# would start it.
if [ -z "$munge_was_up" ]; then
  if [ ! -s /etc/munge/munge.key ]; then
    runuser -u munge -- mungekey --create --keyfile /etc/munge/munge.key
    echo "cluster-test: made a munge key"
  fi
  install -d -o munge -g munge -m 0755 /run/munge
  runuser -u munge -- munged < /dev/null > "$slurm/log/munged.out" 2>&1 ||
    fail "munged did not start: $(tail -n 3 "$slurm/log/munged.out")"
  munged_started=$(pid_of /run/munge/munged.pid)
  [ -n "$munged_started" ] || fail "munged started but wrote no /run/munge/munged.pid"
  echo "cluster-test: munged started (pid $munged_started)"
fi
munge_ok || fail "munge -n | unmunge fails: munged does not answer"

# Their logs go to $slurm/log/; stdout and stderr (messages before they
# detach) to files too, so that no daemon holds this script's output open.
slurm_started=1
for d in slurmctld slurmd; do
  "$d" < /dev/null > "$slurm/log/$d.out" 2>&1 || fail "$d did not start: $(tail -n 3 "$slurm/log/$d.out")"
done
for _ in $(seq 60); do
  state=$(sinfo -h -N -n "$host" -o %T 2> /dev/null || true)
  [ "$state" = idle ] && break; sleep 1
done
[ "$state" = idle ] || fail "node $host is '${state:-not known}' after 60 s, not idle (see $slurm/log/)"
echo "cluster-test: slurmctld and slurmd up, node $host idle"

# --- 3. Every point as one array job into a shared cache. -------------------
# The list's first line is the number of points; task K computes point K.
n=$("$build/cache_points" "${SELECT[@]}" --list | head -n 1)
[[ "$n" =~ ^[0-9]+$ ]] && [ "$n" -gt 0 ] || fail "cache_points ${SELECT[*]} --list gave '$n' points"
cluster_cache=$work/cluster/cache
mkdir -p "$cluster_cache"
t0=$(date +%s)
jobid=$(sbatch --parsable --array="0-$((n - 1))" --chdir="$top" --output="$work/tasks/%a.log" \
  "$top/paper_scripts/cache_points_job.sh" "$build" "$cluster_cache" "${SELECT[@]}")
echo "cluster-test: submitted array job $jobid, $n tasks: cache_points ${SELECT[*]} --index K --cache $cluster_cache --quiet"
# Poll until no task is pending or running (squeue shows only those);
# a line each time more tasks have ended.
shown=-1
while :; do
  queued=$(squeue -h -j "$jobid" -t PENDING,CONFIGURING,RUNNING,COMPLETING,SUSPENDED -r -o %i) ||
    fail "squeue cannot list array job $jobid (see $slurm/log/)"
  left=$(grep -c . <<< "$queued" || true)
  [ "$left" -eq 0 ] && break
  [ $(( $(date +%s) - t0 )) -lt "$timeout" ] || fail "array job $jobid still has $left tasks after $timeout s"
  if [ "$((n - left))" -ne "$shown" ]; then
    shown=$((n - left)); echo "cluster-test: $shown/$n tasks ended, $(( $(date +%s) - t0 )) s"
  fi
  sleep 10
done
array_s=$(( $(date +%s) - t0 ))
# Every task must have completed with exit code 0, each listed once.
scontrol -o show job "$jobid" > "$work/tasks/scontrol.txt" || fail "scontrol cannot show array job $jobid"
ok=$(grep -c 'JobState=COMPLETED .*ExitCode=0:0' "$work/tasks/scontrol.txt" || true)
if [ "$ok" -ne "$n" ]; then
  awk '!/JobState=COMPLETED .*ExitCode=0:0/ { printf "  task"
    for (i = 1; i <= NF; i++) if ($i ~ /^(ArrayTaskId|JobState|ExitCode)=/) printf " %s", $i; print "" }' "$work/tasks/scontrol.txt"
  fail "$ok of $n tasks of array job $jobid completed with exit code 0 (task logs: $work/tasks/)"
fi
echo "cluster-test: all $n tasks of array job $jobid exited 0 in $array_s s"
summary+=("array job $jobid: $n tasks, all exit 0, $array_s s")
stop_slurm  # done with Slurm: its daemons need not wait for the drivers

# The array must have computed every point: cache_points over the whole
# list then reads each one back and computes none.
"$build/cache_points" "${SELECT[@]}" --cache "$cluster_cache" --threads "$(nproc)" --quiet 2> "$work/tasks/recheck.txt" ||
  fail "cache_points over the cluster cache failed: $(cat "$work/tasks/recheck.txt")"
grep -q " 0 computed, $n from cache" "$work/tasks/recheck.txt" ||
  fail "the cluster cache misses points: $(cat "$work/tasks/recheck.txt")"
echo "cluster-test: the cluster cache holds all $n points"
summary+=("cluster cache: all $n points, none left to compute")

# --- 4. The drivers on that cache, a local run, and the comparison. --------
# Each output root holds its cache folder (cache/), so compare_outputs.sh
# pairs the cache files by their keys as well as the figures' files.
t0=$(date +%s)
OUT_ROOT=$work/cluster CACHE=$cluster_cache "$top/paper_scripts/run_figures.sh" "$build" "$figures_study" ||
  fail "the drivers on the cluster cache failed"
cluster_s=$(( $(date +%s) - t0 ))
summary+=("drivers on the cluster cache: $cluster_s s ($work/cluster)")
t0=$(date +%s)
OUT_ROOT=$work/local CACHE=$work/local/cache "$top/paper_scripts/run_figures.sh" "$build" "$figures_study" ||
  fail "the local run failed"
local_s=$(( $(date +%s) - t0 ))
summary+=("local run, own cache: $local_s s ($work/local)")
"$top/paper_scripts/compare_outputs.sh" "$work/local" "$work/cluster" | tee "$work/compare.txt" ||
  fail "the cluster run differs from the local run (see $work/compare.txt)"
summary+=("$(tail -n 1 "$work/compare.txt")")
