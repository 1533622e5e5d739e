#!/usr/bin/env bash
# Set-up, build and run every test (CI runs exactly this).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh release
ctest --preset release "$@"
