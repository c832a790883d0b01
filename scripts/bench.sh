#!/usr/bin/env bash
# Builds the Google Benchmark programs (benchmarks/bench_*.cc) in build/ (Release), runs each
# with console output and JSON into build/bench/<name>.json, then prints a summary table.
# Extra arguments go to every benchmark, e.g. scripts/bench.sh --benchmark_filter=n:100
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/common.sh

hexcut_deps
hexcut_configure -DHEXCUT_BUILD_BENCHMARKS=ON
benches=()
for src in benchmarks/bench_*.cc; do
  benches+=("$(basename "$src" .cc)")
done
hexcut_build --target "${benches[@]}"

out=$HEXCUT_BUILD_DIR/bench
mkdir -p "$out"
for b in "${benches[@]}"; do
  echo "=== $b"
  "$HEXCUT_BUILD_DIR/benchmarks/$b" --benchmark_format=console \
    --benchmark_out="$out/$b.json" --benchmark_out_format=json "$@"
done

python3 - "$out" "${benches[@]}" <<'PY'
import json, os, sys
out, names = sys.argv[1], sys.argv[2:]
rows = []
for n in names:
    with open(os.path.join(out, n + ".json")) as f:
        data = json.load(f)
    for b in data["benchmarks"]:
        if b.get("run_type", "iteration") != "iteration":
            continue
        ms = b["real_time"] * {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}[b.get("time_unit", "ns")]
        rows.append((b["name"], b.get("hexes", 0), ms, b.get("items_per_second", 0)))
print()
print("%-32s %10s %12s %16s" % ("benchmark", "hexes", "time [ms]", "hexes/s"))
print("-" * 73)
for name, hexes, ms, ips in rows:
    print("%-32s %10d %12.1f %16.3g" % (name, hexes, ms, ips))
print("\nJSON: %s/*.json" % out)
PY
