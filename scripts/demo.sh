#!/usr/bin/env bash
# Set-up, build and run the default demo: 20 s of planar MARLO walking at
# 0.8 m/s under the learned-gait controller, then a video of it. Results land
# in out/demo/ (log.csv, diagram.dot/.png, summary.json, walk.mp4; --video is
# relative to --out).
set -euo pipefail
cd "$(dirname "$0")/.."
# Only the simulator (its renderer included) is built: the tests, benchmarks
# and other apps are scripts/test.sh's.
./scripts/build.sh release marlo-sim
./build/release/apps/marlo_sim/marlo-sim --scenario models/scenarios/planar_walk_0.8.yaml \
  --out out/demo --video walk.mp4 "$@"
