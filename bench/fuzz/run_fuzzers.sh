#!/usr/bin/env bash
# Builds the libFuzzer harnesses of tests/fuzz in a separate clang build
# (ASan + UBSan + LeakSanitizer, engine code instrumented for coverage), then
# runs them one after the other for a set time each and prints a table:
# executions per second, total executions, coverage (cov: edges, ft:
# features), corpus size, peak memory and the outcome. Exits 1 when any
# harness crashed, leaked, hung (-timeout), ran out of memory (-rss_limit_mb)
# or failed to build; 0 when all ran their time clean. Not part of ctest.
#
# Usage: bench/fuzz/run_fuzzers.sh [options] [harness ...]
#   --time S        seconds per harness (default 300)
#   --timeout S     an input running longer than this is a hang (default 10)
#   --rss MB        memory limit per harness (default 2048)
#   --max-len B     largest input libFuzzer makes (default 8192)
#   --build DIR     clang build directory (default <repo>/build-fuzzers)
#   --out DIR       logs, corpora, crash inputs, summary.md (default DIR/fuzz-run)
#   --data DIR      ../shared/data, for real headers in the seeds (default <repo>/../shared/data)
#   --jobs N        build jobs (default 2)
#   --no-build      run what is built
#   harness ...     e.g. fuzz_ply fuzz_pcd (default: every one that is built)
# Runs under `nice -n 10`: the machine is shared. Needs clang and
# libclang-rt-dev (scripts/install-deps --bench).
set -euo pipefail

repo="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
time_s=300
timeout_s=10
rss_mb=2048
max_len=8192
build="$repo/build-fuzzers"
out=""
data="$repo/../shared/data"
jobs=2
do_build=1
only=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --time) time_s="$2"; shift 2 ;;
    --timeout) timeout_s="$2"; shift 2 ;;
    --rss) rss_mb="$2"; shift 2 ;;
    --max-len) max_len="$2"; shift 2 ;;
    --build) build="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --data) data="$2"; shift 2 ;;
    --jobs) jobs="$2"; shift 2 ;;
    --no-build) do_build=0; shift ;;
    -h|--help) sed -n '2,24p' "$0"; exit 0 ;;
    -*) echo "run_fuzzers: unknown option $1 (see --help)" >&2; exit 2 ;;
    *) only+=("$1"); shift ;;
  esac
done
[[ -n "$out" ]] || out="$build/fuzz-run"

all=(fuzz_ply fuzz_obj fuzz_stl fuzz_off fuzz_pcd fuzz_manifest fuzz_session fuzz_tum fuzz_protocol)
if [[ ${#only[@]} -gt 0 ]]; then want=("${only[@]}"); else want=("${all[@]}"); fi

cc="$(command -v clang-14 || command -v clang || true)"
cxx="$(command -v clang++-14 || command -v clang++ || true)"
if [[ -z "$cc" || -z "$cxx" ]]; then
  echo "run_fuzzers: clang not found; install clang and libclang-rt-dev (scripts/install-deps --bench)" >&2
  exit 1
fi

if [[ $do_build -eq 1 ]]; then
  # Every target of this build is instrumented (coverage for libFuzzer,
  # ASan, UBSan); -O1 -g without NDEBUG keeps asserts and readable stacks.
  san="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
  cmake -S "$repo" -B "$build" -G Ninja \
    -DCMAKE_C_COMPILER="$cc" -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_FLAGS="$san" -DCMAKE_CXX_FLAGS="$san" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" \
    -DHEADSCAN_BUILD_FUZZERS=ON -DHEADSCAN_BUILD_TESTS=OFF -DHEADSCAN_BUILD_BENCH=OFF \
    -DHEADSCAN_BUILD_GUI=OFF -DHEADSCAN_WERROR=OFF >"$build.configure.log" 2>&1 || {
    echo "run_fuzzers: configure failed, see $build.configure.log" >&2; tail -20 "$build.configure.log" >&2; exit 1; }
  # Build only the harnesses that exist in this tree (fuzz_protocol needs devices/arduino).
  targets=()
  for h in "${want[@]}"; do
    if ninja -C "$build" -t targets all 2>/dev/null | grep -q "^$h:"; then targets+=("$h"); fi
  done
  if [[ ${#targets[@]} -eq 0 ]]; then echo "run_fuzzers: no harness to build" >&2; exit 1; fi
  nice -n 10 ninja -C "$build" -j"$jobs" "${targets[@]}" >"$build.build.log" 2>&1 || {
    echo "run_fuzzers: build failed, see $build.build.log" >&2; tail -30 "$build.build.log" >&2; exit 1; }
fi

mkdir -p "$out"
seeds="$out/seeds"
rm -rf "$seeds"
python3 "$repo/tests/fuzz/make_seeds.py" "$seeds" --data "$data" >/dev/null

scratch_root="/dev/shm/headscan-fuzz-run-$$"
[[ -d /dev/shm ]] || scratch_root="${TMPDIR:-/tmp}/headscan-fuzz-run-$$"
trap 'rm -rf "$scratch_root"' EXIT

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:allocator_may_return_null=0:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"

rows=()
failed=0
started="$(date -u '+%Y-%m-%d %H:%M UTC')"
for h in "${want[@]}"; do
  exe="$build/tests/fuzz/$h"
  if [[ ! -x "$exe" ]]; then
    rows+=("| $h | - | - | - | - | - | - | not built |")
    [[ ${#only[@]} -gt 0 ]] && failed=1  # asked for by name: its absence is a failure
    continue
  fi
  corpus="$out/corpus/$h"
  art="$out/artifacts/$h/"
  log="$out/$h.log"
  mkdir -p "$corpus" "$art"
  rm -f "$art"* 2>/dev/null || true
  dict=()
  [[ -f "$seeds/$h.dict" ]] && dict=(-dict="$seeds/$h.dict")
  echo "run_fuzzers: $h for ${time_s} s ..." >&2
  rc=0
  HEADSCAN_FUZZ_SCRATCH="$scratch_root/$h" nice -n 10 "$exe" \
    -max_total_time="$time_s" -timeout="$timeout_s" -rss_limit_mb="$rss_mb" \
    -malloc_limit_mb="$rss_mb" -max_len="$max_len" -detect_leaks=1 -print_final_stats=1 \
    -artifact_prefix="$art" "${dict[@]}" "$corpus" "$seeds/$h" >"$log" 2>&1 || rc=$?
  rm -rf "$scratch_root/$h"

  statval() { grep -m1 "^stat::$1:" "$log" | awk '{print $2}'; }
  execs="$(statval number_of_executed_units)"
  eps="$(statval average_exec_per_sec)"
  rss="$(statval peak_rss_mb)"
  last="$(grep -E '^#[0-9]+' "$log" | tail -1 || true)"
  cov="$(sed -n 's/.* cov: \([0-9]*\).*/\1/p' <<<"$last")"
  ft="$(sed -n 's/.* ft: \([0-9]*\).*/\1/p' <<<"$last")"
  corp="$(sed -n 's/.* corp: \([0-9]*\).*/\1/p' <<<"$last")"
  if [[ $rc -eq 0 ]]; then
    outcome="clean"
  elif grep -q "ERROR: LeakSanitizer" "$log"; then
    outcome="LEAK"
  elif grep -q "ALARM: working on the last Unit\|ERROR: libFuzzer: timeout" "$log"; then
    outcome="HANG"
  elif grep -q "out-of-memory\|malloc(.*) exceeds limit" "$log"; then
    outcome="OUT OF MEMORY"
  elif grep -q "runtime error:" "$log"; then
    outcome="UNDEFINED BEHAVIOUR"
  elif grep -q "ERROR: AddressSanitizer" "$log"; then
    outcome="CRASH ($(grep -m1 -o 'AddressSanitizer: [a-z-]*' "$log" | cut -d' ' -f2))"
  else
    outcome="CRASH (exit $rc)"
  fi
  artifact="$(ls "$art" 2>/dev/null | head -1 || true)"
  [[ -n "$artifact" ]] && outcome="$outcome: $art$artifact"
  [[ $rc -ne 0 ]] && failed=1
  rows+=("| $h | ${eps:-?} | ${execs:-?} | ${cov:-?} | ${ft:-?} | ${corp:-?} | ${rss:-?} | $outcome |")
done

{
  echo "Fuzzing run of $started, ${time_s} s per harness, -timeout=$timeout_s -rss_limit_mb=$rss_mb -max_len=$max_len"
  echo "(host: $(nproc) cores, load average at the end: $(cut -d' ' -f1-3 /proc/loadavg))"
  echo
  echo "| harness | execs/s | execs | cov | ft | corpus | peak RSS MB | outcome |"
  echo "|---|---:|---:|---:|---:|---:|---:|---|"
  printf '%s\n' "${rows[@]}"
} | tee "$out/summary.md"
echo "run_fuzzers: logs, corpora and crash inputs in $out" >&2
exit $failed
