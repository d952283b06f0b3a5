#!/usr/bin/env bash
# One command for the whole test suite: install what is missing, build, and run every test
# headless (Xvfb with Mesa llvmpipe; Qt's xcb platform, since "offscreen" has no GL here).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
export QT_QPA_PLATFORM=xcb
xvfb-run -a -s "-screen 0 1920x1080x24" \
  ctest --test-dir build --output-on-failure -j"$(nproc)" "$@"
