#!/usr/bin/env bash
# Installs the dependencies, then configures and builds Diaphane into build/ (Release with debug
# info, warnings as errors).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
cmake -S . -B build -G Ninja
cmake --build build -j"$(nproc)"
