#!/usr/bin/env bash
# Runs the libFuzzer targets of lct_fuzz (see lct_fuzz.cpp) for a given time each.
#
#   run_fuzzers.sh [--build DIR] [--seconds S] [--jobs J] [--update-corpus] [TARGET ...]
#
#   --build DIR       build tree of lct_fuzz (default build-fuzz; configured when new: clang++,
#                     -DLCT_BUILD_FUZZERS=ON; lct_fuzz is built or brought up to date)
#   --seconds S       time per target (default 60)
#   --jobs J          targets run at once (default 2)
#   --update-corpus   merge what the runs found into the repository's corpus (corpus/TARGET),
#                     keeping only inputs that add coverage (libFuzzer -merge=1)
#   TARGET            default: every target
#
# Each target starts from corpus/TARGET, copied: a plain run leaves the repository as it was.
# The run fails when any target finds a crash, a sanitizer report, a timeout (20 s for one input)
# or an input using more than 2 GB; the input is kept in $OUT_DIR (default build-fuzz/findings)
# and the log's tail is printed. The last line of each target gives its executions.
set -euo pipefail
HERE="$(cd "$(dirname "$0")" && pwd)"
ROOT="$(cd "$HERE/../../.." && pwd)"
BUILD="$ROOT/build-fuzz"
SECONDS_EACH=60
JOBS=2
UPDATE=0
TARGETS=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) BUILD="$2"; shift 2 ;;
    --seconds) SECONDS_EACH="$2"; shift 2 ;;
    --jobs) JOBS="$2"; shift 2 ;;
    --update-corpus) UPDATE=1; shift ;;
    -h|--help) sed -n 2,18p "$0"; exit 0 ;;
    -*) echo "run_fuzzers.sh: unknown option $1" >&2; exit 2 ;;
    *) TARGETS+=("$1"); shift ;;
  esac
done
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=(medit_mesh medit_sol gmsh off obj ply stl optimize_2 optimize_3)
# absolute: the runs below work in their own directories (a relative, not yet existing --build
# once resolved to a path that the runs could not find)
mkdir -p "$BUILD"
BUILD="$(cd "$BUILD" && pwd)"
case "$SECONDS_EACH" in ''|*[!0-9]*) echo "run_fuzzers.sh: --seconds needs a whole number" >&2; exit 2 ;; esac

if [ ! -f "$BUILD/CMakeCache.txt" ]; then
  command -v clang++ >/dev/null || { echo "run_fuzzers.sh: clang++ not found (Debian: clang)" >&2; exit 2; }
  cmake -S "$ROOT" -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=clang++ -DLCT_BUILD_FUZZERS=ON \
        -DLCT_BUILD_TESTS=OFF -DLCT_BUILD_BENCHMARKS=OFF -DLCT_BUILD_PYTHON=OFF -DLCT_BUILD_DOC=OFF >/dev/null
fi
cmake --build "$BUILD" -j2 --target lct_fuzz >/dev/null # (up to date: nothing to do)
FUZZ="$BUILD/bin/lct_fuzz"
OUT_DIR="${OUT_DIR:-$BUILD/findings}"
WORK="$(mktemp -d)"
trap 'rm -rf "$WORK"' EXIT
mkdir -p "$OUT_DIR"

run_one() {
  local t="$1" dir="$WORK/$1"
  mkdir -p "$dir/corpus" "$dir/artifacts"
  cp -r "$HERE/corpus/$t/." "$dir/corpus/" 2>/dev/null || true
  local rc=0
  (cd "$dir" && "$FUZZ" --target="$t" -max_total_time="$SECONDS_EACH" -timeout=20 -rss_limit_mb=2048 \
      -malloc_limit_mb=2048 -print_final_stats=1 -artifact_prefix="$dir/artifacts/" "$dir/corpus" \
      > "$dir/log" 2>&1) || rc=$?
  local execs
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$dir/log" | grep -o '[0-9]*$' || echo "?")
  if [ "$rc" -ne 0 ]; then
    cp "$dir/artifacts/"* "$OUT_DIR/" 2>/dev/null || true
    echo "FAIL $t (exit $rc, $execs executions); inputs in $OUT_DIR; log tail:"
    tail -40 "$dir/log"
    return 1
  fi
  echo "ok   $t: $execs executions in ${SECONDS_EACH} s, corpus $(ls "$dir/corpus" | wc -l) inputs"
}

fail=0
pids=()
names=()
for t in "${TARGETS[@]}"; do
  [ -d "$HERE/corpus/$t" ] || { echo "run_fuzzers.sh: no target $t" >&2; exit 2; }
  run_one "$t" > "$WORK/$t.result" 2>&1 &
  pids+=($!); names+=("$t")
  while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do sleep 1; done
done
for i in "${!pids[@]}"; do
  wait "${pids[$i]}" || fail=1
  cat "$WORK/${names[$i]}.result"
done
if [ "$UPDATE" -eq 1 ] && [ "$fail" -eq 0 ]; then
  for t in "${TARGETS[@]}"; do
    mkdir -p "$WORK/$t/merged"
    "$FUZZ" --target="$t" -merge=1 "$WORK/$t/merged" "$HERE/corpus/$t" "$WORK/$t/corpus" > "$WORK/$t/merge.log" 2>&1
    rm -rf "$HERE/corpus/$t"; mkdir -p "$HERE/corpus/$t"; cp "$WORK/$t/merged/"* "$HERE/corpus/$t/"
    echo "corpus/$t: $(ls "$HERE/corpus/$t" | wc -l) inputs"
  done
fi
exit $fail
