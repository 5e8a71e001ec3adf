#!/usr/bin/env bash
# The large mode: the tests that run the whole pipeline on a 1.3M-face mesh (minutes, gigabytes),
# skipped by the normal test command, and the sweep over every shipped mesh (the normal command sweeps
# those under 64 KB). Builds first, like scripts/test.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
cd build
MESHPRO_LARGE_TESTS=1 ctest --output-on-failure -V -R 'LargePipeline|Sweep'
