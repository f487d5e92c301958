#!/usr/bin/env bash
# The main job: install what is missing, build, and run the paper's convoy
# scenario as a simulation (tasks appear over time, robots multitask,
# positions from realize() every tick, OpenAMASE-true aircraft orbiting
# them), writing its log, summary.json, snapshots, animation and margin plot
# to out/convoy/.  Then realize the Fig. 1 setting with an
# obstacle and draw it to out/fig1_obstacle.svg.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
bash tools/build.sh -DMTMR_BUILD_TESTS=OFF -DMTMR_BUILD_BENCHMARKS=OFF
mkdir -p out
./build/apps/mtmr simulate data/scenarios/convoy.yaml --out out/convoy
./build/apps/mtmr realize data/scenarios/fig1_obstacle.yaml --svg out/fig1_obstacle.svg
echo "open out/convoy/animation.svg in a browser; snapshots and margins.png are beside it"
