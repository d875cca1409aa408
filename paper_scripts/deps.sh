#!/usr/bin/env bash
# Installs the Debian packages cdrheo needs (as root), or prints the command.
# universal-ctags serves the code-size check of `make test` (paper_scripts/code_size.sh).
# Extra packages after the options are added to the list (`make bench-peers`
# passes the peers' lammps and libsiconos-numerics-dev that way).
# Usage: paper_scripts/deps.sh [--check] [EXTRA_PACKAGE...]
set -euo pipefail
check=
if [ "${1:-}" = "--check" ]; then check=1; shift; fi
pkgs=(cmake g++ make pkg-config git
      libeigen3-dev libgsl-dev libhdf5-dev hdf5-tools
      libgtest-dev libcli11-dev libtomlplusplus-dev gnuplot-nox universal-ctags "$@")
# Installed without their recommends: headless Chromium checks the report page
# and prints it to PDF; its recommends (systemd, avahi, ...) are not needed.
lean_pkgs=(chromium)
missing_of() {
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || echo "$p"
  done
}
mapfile -t missing < <(missing_of "${pkgs[@]}")
mapfile -t missing_lean < <(missing_of "${lean_pkgs[@]}")
if [ ${#missing[@]} -eq 0 ] && [ ${#missing_lean[@]} -eq 0 ]; then
  exit 0
fi
if [ -n "$check" ]; then
  echo "missing packages: ${missing[*]} ${missing_lean[*]}" >&2
  exit 1
fi
if [ "$(id -u)" -eq 0 ]; then
  echo "deps: installing ${missing[*]} ${missing_lean[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  [ ${#missing[@]} -eq 0 ] || apt-get install -y -qq "${missing[@]}" >/dev/null
  [ ${#missing_lean[@]} -eq 0 ] || apt-get install -y -qq --no-install-recommends "${missing_lean[@]}" >/dev/null
else
  echo "deps: missing packages; run as root:" >&2
  [ ${#missing[@]} -eq 0 ] || echo "  sudo apt-get update && sudo apt-get install -y ${missing[*]}" >&2
  [ ${#missing_lean[@]} -eq 0 ] || echo "  sudo apt-get install -y --no-install-recommends ${missing_lean[*]}" >&2
  exit 1
fi
