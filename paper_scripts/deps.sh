#!/usr/bin/env bash
# Installs the Debian packages cdrheo needs (as root), or prints the command.
# Extra packages after the options are added to the list (`make bench-peers`
# passes the peers' lammps and libsiconos-numerics-dev that way).
# Usage: paper_scripts/deps.sh [--check] [EXTRA_PACKAGE...]
set -euo pipefail
check=
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
pkgs=(cmake g++ make pkg-config git
      libeigen3-dev libgsl-dev libhdf5-dev hdf5-tools
      libgtest-dev libcli11-dev gnuplot-nox "$@")
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
if [ -n "$check" ]; then
  echo "missing packages: ${missing[*]}" >&2
  exit 1
fi
if [ "$(id -u)" -eq 0 ]; then
  echo "deps: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}" >/dev/null
else
  echo "deps: missing packages; run as root:" >&2
  echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
