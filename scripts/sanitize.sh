#!/usr/bin/env bash
# Builds and runs the tests under the address and undefined-behaviour
# sanitizers (Debug). Usage: scripts/sanitize.sh [sanitize-plants|sanitize]
#   sanitize-plants (default, what CI runs): the framework and the plants
#     (systems/, plants/) and their tests;
#   sanitize: everything, the walking acceptance scenarios and the install
#     test excepted (a second full build, much slower).
# Leaks inside the Debian libraries are suppressed by tests/sanitizers/lsan.supp.
set -euo pipefail
cd "$(dirname "$0")/.."
preset=${1:-sanitize-plants}
./scripts/build.sh "$preset"
if [[ $preset == sanitize-plants ]]; then
  ctest --preset sanitize-plants
else
  ctest --test-dir "build/$preset" --output-on-failure -j2 -LE 'acceptance|install'
fi
