#!/usr/bin/env bash
# The heap policy's before and after (core/util/HeapPolicy): runs diaphane-bench-render's
# frame-time table with the C library's default heap (DIAPHANE_SYSTEM_HEAP=1) and with freed
# memory kept, alternating, REPEATS times each, and prints per row the median over the runs of
# each run's median wall and list-pass times, and their ratio. The processes alternate so that
# the machine's noise falls on both alike.
#   bench/heap-policy-ab.sh [REPEATS] [diaphane-bench-render options...]
# e.g. bench/heap-policy-ab.sh 3 --no-error --no-occupancy --no-mesh-detail --rows "meshes;hybrid"
set -euo pipefail
repeats=3
if [[ $# -gt 0 && $1 =~ ^[0-9]+$ ]]; then
  repeats=$1
  shift
fi
bench="${DIAPHANE_BENCH_RENDER:-build/bench/diaphane-bench-render}"
[[ -x $bench ]] || { echo "heap-policy-ab: $bench is not built" >&2; exit 2; }
runs=$(mktemp)
trap 'rm -f "$runs" "$runs.out"' EXIT

# One run's frame-time rows as "policy<TAB>mode<TAB>wall ms<TAB>list-pass ms".
frameRows() {
  awk -F' [|] ' -v policy="$1" '
    /^[|] mode [|] wall/ { inTable = 1; next }
    inTable && /^[|]---/ { next }
    inTable && !/^[|]/ { inTable = 0 }
    inTable { sub(/^[|] /, "", $1); split($2, wall, " "); split($5, list, " ");
              print policy "\t" $1 "\t" wall[1] "\t" list[1] }'
}

for ((i = 1; i <= repeats; ++i)); do
  for policy in system kept; do
    if [[ $policy == system ]]; then export DIAPHANE_SYSTEM_HEAP=1; else unset DIAPHANE_SYSTEM_HEAP; fi
    "$bench" "$@" 2>/dev/null >"$runs.out" || { echo "heap-policy-ab: $bench failed" >&2; exit 1; }
    frameRows "$policy" <"$runs.out" >>"$runs"
  done
done

echo "| mode | wall, system heap | wall, kept | speed-up | list pass, system | list pass, kept | speed-up |"
echo "|---|---|---|---|---|---|---|"
awk -F'\t' '
  function median(text,   n, values, i, j, t) {
    n = split(text, values, " ")
    for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j)
      if (values[j] + 0 < values[i] + 0) { t = values[i]; values[i] = values[j]; values[j] = t }
    return n % 2 ? values[(n + 1) / 2] : (values[n / 2] + values[n / 2 + 1]) / 2
  }
  { if (!($2 in seen)) { seen[$2] = 1; order[++rows] = $2 }
    wall[$1, $2] = wall[$1, $2] " " $3; list[$1, $2] = list[$1, $2] " " $4 }
  END {
    for (r = 1; r <= rows; ++r) {
      m = order[r]
      ws = median(wall["system", m]); wk = median(wall["kept", m])
      ls = median(list["system", m]); lk = median(list["kept", m])
      listRatio = lk > 0 ? sprintf("%.2f", ls / lk) : "–"
      printf("| %s | %.1f | %.1f | %.2f | %.1f | %.1f | %s |\n", m, ws, wk, ws / wk, ls, lk,
             listRatio)
    }
  }' "$runs"
