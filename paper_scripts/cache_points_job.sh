#!/usr/bin/env bash
#SBATCH --job-name=cdrheo-points
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
# One cached state point per task of a Slurm array job: task K computes
# point K of the study into the shared cache folder (a point runs on one
# core). Points are file-locked, so tasks and drivers never compute one
# twice; a finished point is read back, not recomputed, so the same array
# can simply be submitted again after a failure, and a killed shear point
# resumes from its checkpoint (<cache file>.ckpt). docs/running.md
# (Clusters) shows the whole path; `make cluster-test` runs it on a
# one-node Slurm of this machine (paper_scripts/cluster_test.sh).
# Usage (the words after CACHE_DIR select the points, as for cache_points):
#   N=$(BUILD_DIR/cache_points --study my_study.toml --list | head -n 1)
#   sbatch --array=0-$((N-1)) paper_scripts/cache_points_job.sh BUILD_DIR CACHE_DIR --study my_study.toml
set -euo pipefail
build=${1:?usage: cache_points_job.sh BUILD_DIR CACHE_DIR --study FILE}
cache=${2:?usage: cache_points_job.sh BUILD_DIR CACHE_DIR --study FILE}
shift 2
exec "$build/cache_points" "$@" --index "${SLURM_ARRAY_TASK_ID:?not a task of an array job}" --cache "$cache" --quiet
