#!/usr/bin/env bash
# Scale-out on this machine (docs/scale-out.md): speed-up and parallel efficiency of one image
# on 1, 2 and 4 PoCL devices in one process (under PoCL's one pool of min(N, cores) threads) and
# on 1, 2 and 4 MPI ranks of one thread each (POCL_MAX_PTHREAD_COUNT=1: PoCL 3.1's name; PoCL 4
# calls it POCL_CPU_MAX_CU_NUM), against one worker on one core and against one process using every core; and the MPI path's
# per-tile cost (the workers' time in MPI calls per tile, from --stats).
#
#   scripts/scale-out.sh [--build-dir DIR] [--reps N] [--scenes a,b] [--size WxH] [--tile N] [--plot PNG]
#
# Every configuration renders `luz render SCENE --width W --height H --tile N --stats -o
# /dev/null` (the SPD files as written: one ray per pixel centre, depth 5), N rounds (default 3)
# with the configurations alternating, so that a change in the machine's load hits all of them;
# the best round's render seconds count. The ray counts of every configuration must equal the
# single worker's (exit 4 otherwise). Prints a Markdown table on stdout; --plot draws speed-up
# against workers (devices and MPI ranks, per scene, beside the ideal) into PNG with gnuplot.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$here/build"
reps=3
scenes="balls_s4,teapot_s12"
size="1920x1080"
tile=64
plot=""
while (($#)); do
  case "$1" in
    --build-dir) build="$(cd "$2" && pwd)"; shift 2 ;;
    --reps) reps="$2"; shift 2 ;;
    --scenes) scenes="$2"; shift 2 ;;
    --size) size="$2"; shift 2 ;;
    --tile) tile="$2"; shift 2 ;;
    --plot) plot="$(realpath -m "$2")"; shift 2 ;;
    *) echo "scale-out.sh: unknown argument $1" >&2; exit 1 ;;
  esac
done
luz="$build/luz"
w="${size%x*}"; h="${size#*x}"
command -v mpirun >/dev/null || { echo "scale-out.sh: mpirun not found (install openmpi-bin)" >&2; exit 1; }
export LUZ_WAIT_FOR_KERNELS=1
one="POCL_MAX_PTHREAD_COUNT=1"

# name|environment|launcher (the luz command follows it). PoCL's pthread devices in one process
# share one pool of worker threads (POCL_MAX_PTHREAD_COUNT is its size, not a device's): two
# devices under a pool of one thread render together as slowly as one device on it (measured:
# balls_s4 1080p 1.16 s against 1.13), so N devices get a pool of min(N, cores) threads, a
# thread a device where there are cores for it.
configs=(
  "1 device, 1 thread|POCL_DEVICES=pthread $one|"
  "2 devices, a thread each|POCL_DEVICES='pthread pthread' POCL_MAX_PTHREAD_COUNT=2|DEVICE_ALL"
  "4 devices, 2 threads in all|POCL_DEVICES='pthread pthread pthread pthread' POCL_MAX_PTHREAD_COUNT=2|DEVICE_ALL"
  "1 process, every core|POCL_DEVICES=pthread|"
  "1 MPI rank|POCL_DEVICES=pthread $one|mpirun --allow-run-as-root -np 1"
  "2 MPI ranks|POCL_DEVICES=pthread $one|mpirun --allow-run-as-root -np 2"
  "4 MPI ranks|POCL_DEVICES=pthread $one|mpirun --allow-run-as-root --oversubscribe -np 4"
)

tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT

run() {  # scene config-index -> the stats line in $tmp/out
  local scene="$1" i="$2" name env launcher device=""
  IFS='|' read -r name env launcher <<<"${configs[$i]}"
  if [[ "$launcher" == DEVICE_ALL ]]; then launcher=""; device="--device all"; fi
  eval "env $env $launcher \"$luz\" render \"$here/tests/scenes/spd/$scene.nff\" --width $w --height $h --tile $tile \
    $device --stats --quiet -o /dev/null" >"$tmp/out" 2>"$tmp/err" || { cat "$tmp/err" >&2; exit 1; }
  tail -n 1 "$tmp/out"
}

json() { python3 -c "import json,sys; j=json.loads(sys.argv[1]); print(eval(sys.argv[2]))" "$1" "$2"; }

echo "| scene | configuration | render s (best of $reps) | speed-up vs 1 thread | efficiency (per core used) | time vs 1 process on every core |"
echo "|---|---|---:|---:|---:|---:|"
IFS=',' read -ra scene_list <<<"$scenes"
for scene in "${scene_list[@]}"; do
  for i in "${!configs[@]}"; do run "$scene" "$i" >/dev/null; done  # warm the kernel caches
  declare -A best=() rays=() overhead=()
  for ((r = 0; r < reps; ++r)); do
    for i in "${!configs[@]}"; do
      line="$(run "$scene" "$i")"
      s="$(json "$line" 'j["seconds"]["render"]')"
      rays[$i]="$(json "$line" 'j["rays"]["total"]')"
      if [[ -z "${best[$i]:-}" ]] || python3 -c "import sys; sys.exit(0 if $s < ${best[$i]} else 1)"; then
        best[$i]="$s"
        # The workers' MPI time per tile against their render time per tile.
        overhead[$i]="$(json "$line" '" ".join("%.1f us/tile in MPI of %.1f ms/tile" % (1e6*d["mpi_seconds"]/max(1,d["tiles"]), 1e3*d["seconds"]/max(1,d["tiles"])) for d in j.get("devices", []) if d["rank"] != 0)')"
      fi
    done
  done
  for i in "${!configs[@]}"; do
    [[ "${rays[$i]}" == "${rays[0]}" ]] || { echo "scale-out.sh: $scene: ${configs[$i]%%|*} traced ${rays[$i]} rays, 1 device ${rays[0]}" >&2; exit 4; }
    IFS='|' read -r name _ _ <<<"${configs[$i]}"
    n=1
    [[ "$name" =~ ^([0-9]+)\  ]] && n="${BASH_REMATCH[1]}"
    [[ "$name" == *"every core"* ]] && n="$(nproc)"
    ((n > $(nproc))) && n="$(nproc)"  # oversubscribed: efficiency over the cores there are
    python3 - "$scene" "$name" "${best[$i]}" "${best[0]}" "${best[3]}" "$n" "$tmp/plot.dat" <<'PY'
import re, sys
scene, name, t, t1, tall, n = sys.argv[1], sys.argv[2], float(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5]), int(sys.argv[6])
speedup = t1 / t
print(f"| {scene} | {name} | {t:.3f} | {speedup:.2f} | {100 * speedup / n:.0f} % | {t / tall:.2f}× |")
# For the plot: workers (devices or ranks) and speed-up.
m = re.match(r"(\d+) (device|MPI)", name)
if m:
    kind = "devices" if m.group(2) == "device" else "MPI ranks"
    with open(sys.argv[7], "a") as f:
        f.write(f"{scene}\t{kind}\t{m.group(1)}\t{speedup:.4f}\n")
PY
  done
  for i in "${!configs[@]}"; do
    [[ -n "${overhead[$i]}" ]] && echo "<!-- $scene ${configs[$i]%%|*}: ${overhead[$i]} -->"
  done
  unset best rays overhead
done

if [[ -n "$plot" ]]; then
  command -v gnuplot >/dev/null || { echo "scale-out.sh: gnuplot not found (install gnuplot-nox)" >&2; exit 1; }
  series=()
  while IFS=$'\t' read -r sc kind; do
    awk -F'\t' -v s="$sc" -v k="$kind" '$1 == s && $2 == k {print $3, $4}' "$tmp/plot.dat" | sort -n > "$tmp/$sc-${kind// /_}.dat"
    series+=("'$tmp/$sc-${kind// /_}.dat' using 1:2 with linespoints title '$sc, $kind'")
  done < <(cut -f1,2 "$tmp/plot.dat" | sort -u)
  cores="$(nproc)"
  gnuplot <<GP
set terminal pngcairo size 800,520 font ",11" noenhanced
set output '$plot'
set title "Speed-up of one image over one single-threaded worker ($w×$h, $cores cores)"
set xlabel "workers (PoCL devices sharing min(N, cores) threads, or MPI ranks of one thread)"
set ylabel "speed-up"
set xrange [0.8:4.2]
set yrange [0:$cores + 0.4]
set xtics (1, 2, 4)
set key left top
set grid
plot $(IFS=,; echo "${series[*]}"), (x < $cores ? x : $cores) with lines dashtype 2 lc rgb "gray" title "ideal ($cores cores)"
GP
  echo "wrote $plot" >&2
fi
