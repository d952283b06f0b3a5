#!/usr/bin/env bash
# Rebuilds data/demo/ from the shared TotalSegmentator data: the real 3 mm abdomen CT crop, and
# one mesh per non-empty organ mask, extracted by our own code (diaphane make-case).
set -euo pipefail
cd "$(dirname "$0")/.."
source_data=../shared/data/totalseg-abdomen-ct
[ -d "$source_data" ] || { echo "make-demo: $source_data is missing" >&2; exit 1; }
[ -x build/app/diaphane ] || scripts/build.sh
rm -rf data/demo/meshes
cp "$source_data/ct-3mm-crop.nii.gz" data/demo/ct.nii.gz
build/app/diaphane make-case data/demo/demo.diaphane.json \
  --name "Abdomen CT, TotalSegmentator demo" \
  data/demo/ct.nii.gz "$source_data/ct-3mm-crop-masks"
du -sh data/demo
