#!/usr/bin/env bash
# Set-up, build and run every test (CI runs exactly this).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/build.sh release
# Formatting is part of the suite: every tracked C++ file as clang-format has it.
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  git ls-files -z '*.cc' '*.h' | xargs -0 clang-format --dry-run --Werror
fi
ctest --preset release "$@"
