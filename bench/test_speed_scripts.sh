#!/usr/bin/env bash
# ctest bench.speed_scripts: the pieces of scripts/speed-table.sh that need neither the Embree
# anchor nor POV-Ray (the whole script is checked by hand with --quick: it needs ../shared/tools).
#   1. scripts/nff_subdivide.py keeps the surface: tetra_s4 split twice has 16x the triangles
#      (`luz info`) and the reference traces exactly the same rays through it.
#   2. scripts/speed_table.py takes the best of the rounds, computes Luz / anchor and the
#      geometric mean, and exits 4 when the two ray counts are more than 1 % apart.
#   3. build/luz_file_bench renders a file in process with the rays `luz render` traces, and
#      speed_table.py takes its least entry (a mean over iterations) for the CLI / in-process column.
#   bench/test_speed_scripts.sh LUZ_BINARY SOURCE_DIR WORK_DIR FILE_BENCH_BINARY
set -euo pipefail
luz="$1" src="$2" work="$3" file_bench="$4"
rm -rf "$work" && mkdir -p "$work/raw"
fail() { echo "FAIL: $*" >&2; exit 1; }

# ---- 1. subdivision
python3 "$src/scripts/nff_subdivide.py" "$src/tests/scenes/spd/tetra_s4.nff" "$work/t2.nff" 2 > /dev/null
"$luz" info "$work/t2.nff" | grep -q '^  triangles: 4096 ' || fail "tetra_s4 split twice: not 4096 triangles"
rays() { "$luz" render "$1" --engine reference --width 64 --height 64 --stats -o /dev/null --quiet |
         tail -n 1 | python3 -c 'import json,sys; print(json.load(sys.stdin)["rays"])'; }
a="$(rays "$src/tests/scenes/spd/tetra_s4.nff")" b="$(rays "$work/t2.nff")"
[[ "$a" == "$b" ]] || fail "the split scene traces other rays: $a against $b"
echo "ok: tetra_s4 split twice: 4096 triangles, the same rays ($a)"

# ---- 2. the table from raw outputs (the formats luz --stats and embree_anchor print)
luz_line() { echo "{\"engine\": \"kernels\", \"device\": \"test\", \"rays\": {\"total\": $1}, \"seconds\": {\"render\": $2, \"bvh\": 0.01}, \"mrays_per_s\": $3}"; }
anchor_line() { echo "mode=whitted rays=$1 seconds=$2 mrays_per_s=0 build_ms=1.0 threads=2"; }
luz_line 1000000 0.5 2.0 > "$work/raw/luz__s1__64x64__1.out"
luz_line 1000000 0.25 4.0 > "$work/raw/luz__s1__64x64__2.out"   # the best round: 4 Mrays/s
anchor_line 1000000 0.125 > "$work/raw/anchor__s1__64x64__1.out"  # 8 Mrays/s
anchor_line 1000000 0.2 > "$work/raw/anchor__s1__64x64__2.out"
luz_line 2000000 1.0 2.0 > "$work/raw/luz__s2__64x64__1.out"
anchor_line 2005000 0.5 > "$work/raw/anchor__s2__64x64__1.out"  # 4.01 Mrays/s, rays 0.25 % apart
echo "# test" > "$work/meta.md"
python3 "$src/scripts/speed_table.py" table "$work/raw" "$work/meta.md" "$work/t.md" "$work/t.csv"
grep -q '^| s1 | 64² | 4.00 | 8.00 | 0.50 |' "$work/t.md" || fail "s1: not the best rounds' 4.00 / 8.00 = 0.50"
grep -q '^| s2 | 64² | 2.00 | 4.01 | 0.50 |' "$work/t.md" || fail "s2: not 2.00 / 4.01"
grep -q '^| \*\*geometric mean, all\*\* | | | | \*\*0.50\*\*' "$work/t.md" || fail "geometric mean not 0.50"
anchor_line 1100000 0.1 > "$work/raw/anchor__s1__64x64__3.out"  # 10 % more rays than Luz
rc=0
python3 "$src/scripts/speed_table.py" table "$work/raw" "$work/meta.md" "$work/t.md" "$work/t.csv" || rc=$?
[[ $rc -eq 4 ]] || fail "ray counts 10 % apart: exit $rc, not 4"
grep -q 'Ray counts differ' "$work/t.md" || fail "ray counts 10 % apart: the table does not say so"
echo "ok: speed_table.py: best rounds, ratios, geometric mean, the ray-count check"

# ---- 3. the in-process figure: luz_file_bench against `luz render`, and its column
rm -f "$work/raw/anchor__s1__64x64__3.out"
"$file_bench" --file=tetra="$src/tests/scenes/spd/tetra_s4.nff" --size=32x32 --benchmark_min_time=0.01 \
  --benchmark_out="$work/fb.json" --benchmark_out_format=json > "$work/fb.log" 2>&1 ||
  { cat "$work/fb.log" >&2; fail "luz_file_bench failed"; }
fb_rays="$(python3 -c 'import json,sys; print(int(json.load(open(sys.argv[1]))["benchmarks"][0]["rays"]))' "$work/fb.json")"
cli_rays="$(LUZ_WAIT_FOR_KERNELS=1 "$luz" render "$src/tests/scenes/spd/tetra_s4.nff" --width 32 --height 32 --stats -o /dev/null --quiet |
            tail -n 1 | python3 -c 'import json,sys; print(json.load(sys.stdin)["rays"]["total"])')"
[[ "$fb_rays" == "$cli_rays" ]] || fail "luz_file_bench traced $fb_rays rays, luz render $cli_rays"
rc=0
"$file_bench" --file=x=/no/such/scene.nff --size=8x8 > "$work/fb-missing.log" 2>&1 || rc=$?
[[ $rc -eq 1 ]] || fail "a missing file: exit $rc, not 1"
grep -q "/no/such/scene.nff" "$work/fb-missing.log" || fail "a missing file: the message does not name it"
inproc_json() {  # rays, then iteration times in ms
  local rays="$1"; shift
  python3 - "$rays" "$@" <<'PY'
import json, sys
rays = int(sys.argv[1])
print(json.dumps({"benchmarks": [{"name": "render/s/64x64/manual_time", "run_type": "iteration", "real_time": float(t),
                                  "time_unit": "ms", "rays": rays} for t in sys.argv[2:]]}))
PY
}
inproc_json 1000000 250 200 300 > "$work/raw/inproc__s1__64x64__1.out"  # the least: 0.2 s, CLI 0.25 s
python3 "$src/scripts/speed_table.py" table "$work/raw" "$work/meta.md" "$work/t.md" "$work/t.csv"
grep -q '^| s1 | 64² | 4.00 | 8.00 | 0.50 | 5.00 | 1.25 |' "$work/t.md" || fail "s1: not 5.00 Mrays/s in process, CLI / in-process 1.25"
grep -q '^| s2 | 64² | 2.00 | 4.01 | 0.50 | n/a | n/a |' "$work/t.md" || fail "s2: no in-process run, not n/a"
inproc_json 900000 150 > "$work/raw/inproc__s1__64x64__2.out"  # the best round, with other rays than luz render's
rc=0
python3 "$src/scripts/speed_table.py" table "$work/raw" "$work/meta.md" "$work/t.md" "$work/t.csv" || rc=$?
[[ $rc -eq 4 ]] || fail "in-process rays apart from the CLI's: exit $rc, not 4"
echo "ok: luz_file_bench traces luz render's $cli_rays rays; the in-process column and its ray check"
