#!/usr/bin/env bash
# Configures and builds mtmr in build/ (RelWithDebInfo, with line tables only:
# -O2 -g1).  Extra arguments go to cmake's configure step; for full debug
# information pass "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g -DNDEBUG" (it makes
# the CGAL translation units compile about 1.8 times slower: geometry/
# visibility.cc 50 s against 28 s with gcc 12).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" "$@" >/dev/null
cmake --build build -j "$(nproc)"
