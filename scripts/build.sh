#!/usr/bin/env bash
# Installs the Debian packages, configures (once) and builds incrementally.
# Usage: scripts/build.sh [preset] [ninja targets...]   (preset: release)
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-release}
shift || true
./scripts/install-deps.sh
if [[ ! -f build/$preset/build.ninja ]]; then
  cmake --preset "$preset" >/dev/null
fi
cmake --build --preset "$preset" ${1:+--target "$@"}
