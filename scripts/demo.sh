#!/usr/bin/env bash
# Set-up, build and run the default demo; results land in out/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh release
./build/release/apps/marlo_pendulum_demo/marlo-pendulum-demo --out out/demo "$@"
