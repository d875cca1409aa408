#!/bin/sh
# Build the Siconos peer (needs: apt-get install -y libsiconos-numerics-dev)
set -e
# cdrheo: builds in the current directory from the sources beside this script
src="$(dirname "$0")"
g++ -O2 -std=c++17 -Wall -Wextra -I/usr/include/siconos -I/usr/include/siconos/numerics \
    "$src/peer_fc2d.cpp" -o peer_fc2d -lsiconos_numerics
