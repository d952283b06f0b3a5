#!/usr/bin/env bash
# The paper's settings on a machine with an NVIDIA GPU: 1280x720, 1024 samples, the Case 1 and
# Case 2 sizes, ours against the paper's variant and VTK's depth peeling. Headless: an X server
# on the NVIDIA driver if one runs ($DISPLAY), otherwise Xvfb with the NVIDIA GLX vendor library
# (libglvnd picks it through __GLX_VENDOR_LIBRARY_NAME), so that GL does not fall back to Mesa.
# The script refuses to report numbers from a software renderer. Not yet run on an NVIDIA
# machine (none was available): the Xvfb path in particular is unproven there.
# Usage: scripts/bench-gpu.sh [OUT_DIR]   (builds first; results in OUT_DIR, default bench-gpu)
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-bench-gpu}"
scripts/build.sh
export QT_QPA_PLATFORM=xcb
run() {
  build/bench/diaphane-bench --scenes paper-case-1,paper-case-2 --sizes 1280x720 --samples 1024 \
    --frames 20 --warmup 5 --reference-pixels 20000 --out "$out"
}
if [ -n "${DISPLAY:-}" ]; then
  run
else
  export __GLX_VENDOR_LIBRARY_NAME=nvidia
  xvfb-run -a -s "-screen 0 1920x1080x24" bash -c "$(declare -f run); out='$out'; run"
fi
# The GL line of the results names the renderer that ran; llvmpipe means the GPU was not used.
if grep -q llvmpipe "$out/results.md"; then
  echo "bench-gpu: the frames ran on llvmpipe, not on the GPU; see $out/results.md" >&2
  exit 1
fi
echo "bench-gpu: results in $out/results.md, $out/results.json and $out/plots/"
