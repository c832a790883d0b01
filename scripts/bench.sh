#!/usr/bin/env bash
# Builds the Google Benchmark programs (benchmarks/bench_*.cc) in build/ (Release), runs each
# with console output and JSON into build/bench/<name>.json, then prints a summary table.
# Extra arguments go to every benchmark, e.g. scripts/bench.sh --benchmark_filter=n:100
#
# bench_stages runs one process per benchmark instance, smallest first: peak RSS is a process-wide
# high-water mark, so only then is its memory figure that of one case. The per-instance JSON is
# merged into build/bench/bench_stages.json and shown as a per-stage table.
# If ../shared/eval and ../shared/cases exist, the hexcut CLI is also compared with re-meshing by
# gmsh on the public cases (scripts/compare_gmsh.py).
#
# Environment: BENCH_MAX_HEXES=200000 leaves out bench_stages' 1M and 2M cases (quick run);
# BENCH_PROGRAMS="bench_stages" runs only the named programs; BENCH_GMSH=0 skips the comparison.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/common.sh

shared=../shared
compare=0
if [ "${BENCH_GMSH:-1}" != 0 ] && [ -f "$shared/eval/gmsh_remesh.py" ] && [ -d "$shared/cases" ]; then
  compare=1
fi

hexcut_deps
hexcut_configure -DHEXCUT_BUILD_BENCHMARKS=ON
benches=()
if [ -n "${BENCH_PROGRAMS:-}" ]; then
  read -r -a benches <<<"$BENCH_PROGRAMS"
else
  for src in benchmarks/bench_*.cc; do
    benches+=("$(basename "$src" .cc)")
  done
fi
targets=("${benches[@]}")
if [ $compare = 1 ]; then targets+=(hexcut-cli hexcut-info); fi
hexcut_build --target "${targets[@]}"

out=$HEXCUT_BUILD_DIR/bench
mkdir -p "$out"

# bench_stages: list the instances (the user's filter applies), run each alone, merge the JSON.
run_stages() {
  local bin=$HEXCUT_BUILD_DIR/benchmarks/bench_stages parts=$out/bench_stages.d name i=0
  rm -rf "$parts"
  mkdir -p "$parts"
  while read -r name; do
    [ -n "$name" ] || continue
    i=$((i + 1))
    # Our filter goes last so that it wins over one in "$@".
    "$bin" --benchmark_format=console --benchmark_out="$parts/$(printf %02d $i).json" \
      --benchmark_out_format=json "$@" --benchmark_filter="^$name\$" ||
      echo "bench_stages: $name failed (exit $?)" >&2
  done < <("$bin" --benchmark_list_tests "$@")
  python3 - "$out/bench_stages.json" "$parts"/*.json <<'PY'
import json, sys
merged = None
for p in sys.argv[2:]:
    try:
        with open(p) as f:
            d = json.load(f)
    except (OSError, ValueError):
        continue  # a crashed run leaves no or half a file
    if merged is None:
        merged = d
    else:
        merged["benchmarks"] += d["benchmarks"]
with open(sys.argv[1], "w") as f:
    json.dump(merged or {"benchmarks": []}, f, indent=2)
PY
}

for b in "${benches[@]}"; do
  echo "=== $b"
  if [ "$b" = bench_stages ]; then
    run_stages "$@"
  else
    "$HEXCUT_BUILD_DIR/benchmarks/$b" --benchmark_format=console \
      --benchmark_out="$out/$b.json" --benchmark_out_format=json "$@"
  fi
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

# bench_stages: one row per geometry and size, times in ms.
path = os.path.join(out, "bench_stages.json")
if "bench_stages" in names and os.path.exists(path):
    with open(path) as f:
        runs = [b for b in json.load(f)["benchmarks"] if b.get("run_type", "iteration") == "iteration"]
    stages = ["setup", "nages", "classify", "match_points", "match_edges", "match_faces", "pillow", "delete", "smooth"]
    io = {"read_s", "topology_s", "cut_s", "write_s"}
    for b in runs:  # stages a newer cutter may add, after the known ones
        stages += [k[:-2] for k in b if k.endswith("_s") and k not in io and k[:-2] not in stages]
    short = {"match_points": "m_pts", "match_edges": "m_edges", "match_faces": "m_faces"}
    cols = ["read", "topo"] + [short.get(s, s) for s in stages] + ["cut", "write"]
    print("\nbench_stages (times in ms; cut/(r+t) = cut / (read + topology); B/hex = peak RSS / input hexes)")
    head = "%-13s %4s %8s " % ("geometry", "n", "hexes") + " ".join("%8s" % c for c in cols)
    head += " %9s %8s %6s %6s %6s" % ("cut/(r+t)", "peak MB", "B/hex", "SJmin", "SJavg")
    print(head)
    print("-" * len(head))
    for b in runs:
        parts = b["name"].split("/")
        geo, n = parts[0].replace("BM_", ""), parts[1]
        if b.get("error_occurred"):
            print("%-13s %4s  error: %s" % (geo, n, b.get("error_message", "")))
            continue
        ms = lambda k: "%8.1f" % (b[k] * 1e3) if k in b else "%8s" % "-"
        line = "%-13s %4s %8d " % (geo, n, b.get("hexes", 0))
        line += " ".join(ms(k) for k in ["read_s", "topology_s"] + [s + "_s" for s in stages] + ["cut_s", "write_s"])
        line += " %9.1f %8.0f %6.0f %6.3f %6.3f" % (b.get("cut_over_read_topo", 0), b.get("peak_rss_mb", 0),
                                                  b.get("bytes_per_hex", 0), b.get("sj_min", 0), b.get("sj_avg", 0))
        print(line)
print("\nJSON: %s/*.json" % out)
PY

if [ $compare = 1 ]; then
  echo
  echo "=== hexcut vs gmsh re-meshing ($shared/cases)"
  /usr/bin/python3 scripts/compare_gmsh.py "$shared/cases" "$shared/eval" "$HEXCUT_BUILD_DIR" "$out/gmsh"
fi
