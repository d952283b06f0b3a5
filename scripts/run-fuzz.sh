#!/usr/bin/env bash
# scripts/run-fuzz.sh [seconds-per-target]   (default 60)
#
# Builds the libFuzzer targets of fuzz/ into build-fuzz/ (clang-14, ASan + UBSan; run
# scripts/install-deps.sh first, this script installs nothing), builds each target's seed corpus
# (generated files plus small real DICOM files from ../shared/data), runs every target for the
# given time, and prints per target: executions, coverage, and the corpus reached. Exits non-zero
# when any target found a crash, leak, timeout or out-of-memory, naming each input it left in
# build-fuzz/fuzz-findings/<target>/. See docs/fuzzing.md.
#
# Environment: DIAPHANE_FUZZ_BUILD (default build-fuzz), DIAPHANE_SHARED_DATA (default
# ../shared/data beside the repository), DIAPHANE_FUZZ_TARGETS (space-separated subset),
# DIAPHANE_FUZZ_JOBS (build parallelism, default nproc).
set -euo pipefail

seconds="${1:-60}"
case "$seconds" in '' | *[!0-9]*) echo "usage: $0 [seconds-per-target]" >&2; exit 2 ;; esac

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${DIAPHANE_FUZZ_BUILD:-$repo/build-fuzz}"
shared="${DIAPHANE_SHARED_DATA:-$repo/../shared/data}"
jobs="${DIAPHANE_FUZZ_JOBS:-$(nproc)}"

# A fixed seed makes a run repeatable on the same code and seeds (CI), so that a finding can be
# replayed; DIAPHANE_FUZZ_SEED=0 lets libFuzzer pick one, for longer exploratory runs.
fuzz_seed="${DIAPHANE_FUZZ_SEED:-1}"
# Per-input limits: a reader that takes 10 s or 2 GiB on one small input is a finding.
per_input_timeout_s=10
rss_limit_mb=2048
# Seeds from real data: small files only, so that each input runs in milliseconds.
seed_max_bytes=65536
seed_max_files=200

for tool in clang-14 clang++-14 cmake ninja; do
  command -v "$tool" >/dev/null || { echo "run-fuzz: $tool missing; run scripts/install-deps.sh" >&2; exit 2; }
done

launcher=()
if command -v ccache >/dev/null; then
  launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
fi

build_start=$(date +%s)
cmake -S "$repo" -B "$build" -G Ninja -DDIAPHANE_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 "${launcher[@]}"
cmake --build "$build" -j"$jobs"
build_s=$(( $(date +%s) - build_start ))
echo "run-fuzz: configure and build took ${build_s} s"

read -r -a targets <<<"${DIAPHANE_FUZZ_TARGETS:-$(tr '\n' ' ' <"$build/fuzz/targets.txt")}"

# --- seed corpora -------------------------------------------------------------------------
seeds="$build/fuzz-seeds"
rm -rf "$seeds"
"$build/fuzz/diaphane-fuzz-seeds" "$seeds"
cp "$repo/data/demo/demo.diaphane.json" "$seeds/fuzz_case_file/"

is_dicom() {  # "DICM" after the 128-byte preamble, or a .dcm name
  [[ "$1" == *.dcm ]] || [ "$(head -c 132 "$1" | tail -c 4 | tr -d '\0')" = "DICM" ]
}
mkdir -p "$seeds/fuzz_dicom"
dicom_count=0
if [ -d "$shared" ]; then
  while IFS= read -r -d '' file; do
    [ "$dicom_count" -lt "$seed_max_files" ] || break
    is_dicom "$file" || continue
    name="${file#"$shared"/}"
    cp "$file" "$seeds/fuzz_dicom/${name//\//_}"
    dicom_count=$((dicom_count + 1))
  done < <(find "$shared/pydicom-testfiles" "$shared/transfer-syntaxes" "$shared/wg04-compressed" \
             -type f -size -"$((seed_max_bytes + 1))"c -print0 2>/dev/null | sort -z)
else
  echo "run-fuzz: no shared data at $shared; fuzz_dicom starts from an empty corpus" >&2
fi
echo "run-fuzz: $dicom_count DICOM seeds (at most $seed_max_files files of at most $seed_max_bytes bytes)"

# --- runs ---------------------------------------------------------------------------------
corpora="$build/fuzz-corpus"
findings="$build/fuzz-findings"
logs="$build/fuzz-logs"
export TMPDIR="$build/fuzz-tmp"  # the targets' private input files, kept out of /tmp
mkdir -p "$corpora" "$findings" "$logs" "$TMPDIR"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:allocator_may_return_null=0:handle_abort=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
# The leaks inside libraries outside this repository that the sanitized tests suppress too
# (tests/sanitizers/lsan.supp says why for each).
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$repo/tests/sanitizers/lsan.supp:print_suppressions=0}"

count_files() { find "$1" -type f | wc -l; }
count_bytes() { find "$1" -type f -printf '%s\n' | awk '{ s += $1 } END { print s + 0 }'; }

rows=()
failed=()
for target in "${targets[@]}"; do
  # Findings of an earlier run must not count against this one.
  rm -rf "${findings:?}/$target"
  mkdir -p "$corpora/$target" "$findings/$target" "$seeds/$target"
  dict=()
  [ -f "$repo/fuzz/dict/$target.dict" ] && dict=(-dict="$repo/fuzz/dict/$target.dict")
  # The committed regression inputs run first, under the sanitizers (a leak shows only here).
  regressions=()
  [ -d "$repo/tests/io/data/fuzz-regressions/$target" ] && regressions=("$repo/tests/io/data/fuzz-regressions/$target")
  log="$logs/$target.log"
  echo "run-fuzz: $target for ${seconds} s"
  status=0
  # Kill a target that ignores -max_total_time (a hang inside one input past -timeout).
  timeout --kill-after=30 $((seconds + per_input_timeout_s + 60)) \
    "$build/fuzz/$target" "${dict[@]}" -seed="$fuzz_seed" -max_total_time="$seconds" -timeout="$per_input_timeout_s" \
    -rss_limit_mb="$rss_limit_mb" -print_final_stats=1 -artifact_prefix="$findings/$target/" \
    "$corpora/$target" "$seeds/$target" "${regressions[@]}" >"$log" 2>&1 || status=$?
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  last=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  cov=$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")
  corp=$(sed -n 's/.* corp: \([0-9]*\/[0-9]*[a-zA-Z]*\).*/\1/p' <<<"$last")
  artifacts=$(find "$findings/$target" -type f \( -name 'crash-*' -o -name 'leak-*' -o -name 'timeout-*' -o -name 'oom-*' \) | sort)
  result="ok"
  if [ "$status" -ne 0 ] || [ -n "$artifacts" ]; then
    result="FINDING (exit $status)"
    failed+=("$target")
  fi
  rows+=("$(printf '%-16s %12s %7s %14s %10s %12s  %s' "$target" "${execs:-?}" "${cov:-?}" "${corp:-?}" \
    "$(count_files "$corpora/$target")" "$(count_bytes "$corpora/$target")" "$result")")
  if [ -n "$artifacts" ]; then
    while IFS= read -r artifact; do echo "run-fuzz: $target left ${artifact#"$repo"/}"; done <<<"$artifacts"
  elif [ "$status" -ne 0 ]; then
    echo "run-fuzz: $target exited with $status and no input; see ${log#"$repo"/}"
  fi
done

echo
echo "run-fuzz: ${seconds} s per target; build ${build_s} s; logs in ${logs#"$repo"/}"
printf '%-16s %12s %7s %14s %10s %12s  %s\n' target executions cov "corp (libFuzzer)" "corpus files" "corpus bytes" result
printf '%s\n' "${rows[@]}"
if [ ${#failed[@]} -gt 0 ]; then
  echo "run-fuzz: findings in ${failed[*]}; inputs under ${findings#"$repo"/}/<target>/" >&2
  exit 1
fi
echo "run-fuzz: no findings"
