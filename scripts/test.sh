#!/usr/bin/env bash
# Installs missing dependencies, builds everything in build/ (Release), runs the test suite, the
# core suite and the fuzz replays under ASan + UBSan (build-asan/; the kernel suite too with
# HEXCUT_SANITIZE_KERNEL=1) and, when ../shared/eval exists, the evaluation cases (skip with
# HEXCUT_SKIP_EVAL=1).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/common.sh

hexcut_deps
# the evaluator's packages first: some ctests (info vs eval, the family batch) use them
if [ "${HEXCUT_SKIP_EVAL:-0}" != "1" ] && [ -d ../shared/eval ]; then sh ../shared/eval/setup.sh; fi
hexcut_configure
hexcut_build
ctest --test-dir "$HEXCUT_BUILD_DIR" --output-on-failure

# The core suite and the fuzz regression replays again under ASan + UBSan (any report fails the
# run); skip with HEXCUT_SKIP_SANITIZE=1. The kernel suite too with HEXCUT_SANITIZE_KERNEL=1:
# its CGAL-heavy files take about 10 minutes each to compile under ASan on 2 cores, more than
# the CI budget leaves.
if [ "${HEXCUT_SKIP_SANITIZE:-0}" != "1" ]; then
  asan=$HEXCUT_BUILD_DIR-asan
  fuzz_targets="mesh tool vtu inp exodus"  # (libexodusii-dev is one of hexcut_deps' packages)
  targets="hexcut_core_tests $(printf 'hexcut_replay_%s ' $fuzz_targets)"
  if [ "${HEXCUT_SANITIZE_KERNEL:-0}" = "1" ]; then targets="$targets hexcut_kernel_tests"; fi
  cmake -S . -B "$asan" -DCMAKE_BUILD_TYPE=Release -DHEXCUT_SANITIZE=address,undefined \
    -DHEXCUT_BUILD_EXAMPLES=OFF -DHEXCUT_BUILD_BENCHMARKS=OFF
  cmake --build "$asan" -j"$(nproc)" --target $targets
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    "$asan/tests/hexcut_core_tests"
  for t in $fuzz_targets; do
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$asan/tests/fuzz/hexcut_replay_$t" tests/fuzz/corpus/$t tests/fuzz/regression/$t
  done
  if [ "${HEXCUT_SANITIZE_KERNEL:-0}" = "1" ]; then
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$asan/tests/hexcut_kernel_tests"
  fi
fi

if [ "${HEXCUT_SKIP_EVAL:-0}" = "1" ]; then
  echo "hexcut: HEXCUT_SKIP_EVAL=1, evaluation skipped"
elif [ -d ../shared/eval ]; then
  case $HEXCUT_BUILD_DIR in /*) bin=$HEXCUT_BUILD_DIR ;; *) bin=$PWD/$HEXCUT_BUILD_DIR ;; esac
  HEXCUT="$bin/examples/hexcut" ../shared/eval/run_cases.sh ../shared/cases "$HEXCUT_BUILD_DIR/eval_out"
else
  echo "hexcut: ../shared/eval not found, evaluation skipped"
fi
