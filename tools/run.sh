#!/usr/bin/env bash
# The main job: install what is missing, build, and realize the paper's Fig. 1
# setting with an obstacle, writing its picture to out/fig1_obstacle.svg.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh -DMTMR_BUILD_TESTS=OFF -DMTMR_BUILD_BENCHMARKS=OFF
mkdir -p out
./build/apps/mtmr check data/scenarios/fig1_obstacle.yaml --method both
./build/apps/mtmr realize data/scenarios/fig1_obstacle.yaml --svg out/fig1_obstacle.svg
echo "picture: out/fig1_obstacle.svg"
