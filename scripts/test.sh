#!/usr/bin/env bash
# Installs missing dependencies, builds everything in build/ (Release), runs the test suite and,
# when ../shared/eval exists, the evaluation cases (skip with HEXCUT_SKIP_EVAL=1).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/common.sh

hexcut_deps
# the evaluator's packages first: some ctests (info vs eval, the family batch) use them
if [ "${HEXCUT_SKIP_EVAL:-0}" != "1" ] && [ -d ../shared/eval ]; then sh ../shared/eval/setup.sh; fi
hexcut_configure
hexcut_build
ctest --test-dir "$HEXCUT_BUILD_DIR" --output-on-failure

if [ "${HEXCUT_SKIP_EVAL:-0}" = "1" ]; then
  echo "hexcut: HEXCUT_SKIP_EVAL=1, evaluation skipped"
elif [ -d ../shared/eval ]; then
  case $HEXCUT_BUILD_DIR in /*) bin=$HEXCUT_BUILD_DIR ;; *) bin=$PWD/$HEXCUT_BUILD_DIR ;; esac
  HEXCUT="$bin/examples/hexcut" ../shared/eval/run_cases.sh ../shared/cases "$HEXCUT_BUILD_DIR/eval_out"
else
  echo "hexcut: ../shared/eval not found, evaluation skipped"
fi
