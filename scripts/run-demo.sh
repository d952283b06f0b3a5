#!/usr/bin/env bash
# One command for a new user: install what is missing, build, and open the bundled demo case.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
exec build/app/diaphane "$@"
