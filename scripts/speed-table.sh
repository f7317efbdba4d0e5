#!/usr/bin/env bash
# Speed as a user meets it: `luz render` against the independent Embree anchor
# (../shared/tools/embree_anchor) and POV-Ray 3.7, whole processes, in ONE run (docs/bench.md,
# "The anchor"). Writes docs/speed-table.md and docs/speed-table.csv (with --scaling also
# docs/speed-scaling.{md,csv,png}).
#
#   scripts/speed-table.sh [--build-dir DIR] [--reps N] [--scenes a,b] [--sizes WxH,WxH]
#                          [--pixels N] [--luz-primary-args "ARGS"] [--no-pov] [--no-build]
#                          [--scaling] [--scaling-only] [--scaling-max-level K] [--quick] [--out-dir DIR]
#
# What it does:
#   - builds ../shared/tools/embree_anchor into DIR/embree-anchor (never copied into the repo)
#     and `luz` and `luz_file_bench` (DIR, default build/);
#   - makes bunny.nff and benchy.nff from ../shared/scenes/models/{stanford-bunny,3dbenchy}.obj
#     with ../shared/tools/obj2nff.py (into DIR/speed-table/), so both tracers read one file;
#   - for every scene (balls_s4, teapot_s12, tetra_s6 of tests/scenes/spd/, bunny, benchy) and
#     size (512x512, 1920x1080): `luz render SCENE --stats -o /dev/null --width W --height H`
#     and `embree_anchor --mode whitted --cutoff 0 --no-image --width W --height H SCENE`, N
#     rounds (default 3), Luz and the anchor alternating, so that a change in the machine's load
#     hits both; the best of the rounds counts, and the two ray counts must agree within 1 %;
#   - beside each `luz render`, the same render in one process (build/luz_file_bench: the public
#     API, one warm-up render, then timed renders by their own render seconds), so that what a
#     one-shot render pays beyond the renders after it shows as the CLI / in-process ratio;
#   - at the first size: the anchor's --packets primary mode beside Luz's primary-only render
#     (`luz render --primary-only`; --luz-primary-args "" leaves the column n/a), and
#     POV-Ray on balls_s4 and teapot_s12 through ../shared/tools/nff2pov.py with the settings
#     its README gives (its "Trace Time");
#   - each Luz figure's error against the double reference: `luz verify` on --pixels (default
#     1000) seeded random pixels of the same scene and size (PSNR over the sample, max abs).
#
# The SPD scenes are rendered as the NFF files say (one ray per pixel centre, depth 5, no
# cut-off), not with --spd (513x513 corner rays): that is the anchor's ray tree.
# --quick: 128x128 only, one round, 200 verify pixels, output in DIR/speed-table-quick/ (not
# docs/): for checking the script, never for figures. --scaling adds the scaling run (slow):
# teapot_s12 and bunny at 256^2 .. 4096^2, and tetra_s4 with its triangles split 4^k times,
# k = 0 .. --scaling-max-level (default 6: 256 to 1,048,576 triangles) at 512^2.
# Exit status: 0; 1 a failed run or tool (its output is named); 4 ray counts that disagree.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
args="$*"
shared="$here/../shared"
build="$here/build"
reps=3
scenes="balls_s4,teapot_s12,tetra_s6,bunny,benchy"
sizes="512x512,1920x1080"
pixels=1000
luz_primary_args="${LUZ_PRIMARY_ARGS:---primary-only}"
do_pov=1
do_build=1
do_table=1
do_scaling=0
max_level=6
quick=0
out=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --build-dir) build="$(realpath -m "$2")"; shift 2 ;;
    --reps) reps="$2"; shift 2 ;;
    --scenes) scenes="$2"; shift 2 ;;
    --sizes) sizes="$2"; shift 2 ;;
    --pixels) pixels="$2"; shift 2 ;;
    --luz-primary-args) luz_primary_args="$2"; shift 2 ;;
    --no-pov) do_pov=0; shift ;;
    --no-build) do_build=0; shift ;;
    --scaling) do_scaling=1; shift ;;
    --scaling-only) do_scaling=1; do_table=0; shift ;;
    --scaling-max-level) max_level="$2"; shift 2 ;;
    --quick) quick=1; shift ;;
    --out-dir) out="$(realpath -m "$2")"; shift 2 ;;
    -h|--help) sed -n '2,34p' "$0"; exit 0 ;;
    *) echo "speed-table.sh: unknown option $1 (--help lists them)" >&2; exit 1 ;;
  esac
done
if [[ $quick -eq 1 ]]; then
  sizes="128x128"; reps=1; pixels=200
  [[ $max_level -gt 3 ]] && max_level=3
fi
work="$build/speed-table$([[ $quick -eq 1 ]] && echo -quick || true)"
[[ -z "$out" ]] && out="$([[ $quick -eq 1 ]] && echo "$work" || echo "$here/docs")"
raw="$work/raw"
rm -rf "$raw"
mkdir -p "$raw" "$out"

die() { echo "speed-table.sh: $*" >&2; exit 1; }
for f in "$shared/tools/embree_anchor/CMakeLists.txt" "$shared/tools/obj2nff.py" "$shared/tools/nff2pov.py"; do
  [[ -f "$f" ]] || die "$f: not found (the measurement tools live in ../shared/tools beside the repository)"
done

# ---- build -----------------------------------------------------------------------------------
luz="$build/luz"
file_bench="$build/luz_file_bench"
anchor="$build/embree-anchor/embree_anchor"
if [[ $do_build -eq 1 ]]; then
  echo "== building luz and the anchor" >&2
  if [[ ! -f "$build/CMakeCache.txt" ]]; then
    cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" 2>&1 ||
      { cat "$work/configure.log" >&2; die "configuring $build failed"; }
  fi
  cmake --build "$build" --target luz luz_file_bench -j"$(nproc)" > "$work/build-luz.log" 2>&1 ||
    { tail -n 30 "$work/build-luz.log" >&2; die "building luz failed ($work/build-luz.log)"; }
  cmake -S "$shared/tools/embree_anchor" -B "$build/embree-anchor" -DCMAKE_BUILD_TYPE=Release \
    > "$work/build-anchor.log" 2>&1 &&
    cmake --build "$build/embree-anchor" -j"$(nproc)" >> "$work/build-anchor.log" 2>&1 ||
    { tail -n 30 "$work/build-anchor.log" >&2
      die "building the anchor failed ($work/build-anchor.log; scripts/install-deps.sh installs what it needs)"; }
fi
[[ -x "$luz" ]] || die "$luz: not built (drop --no-build)"
[[ -x "$file_bench" ]] || die "$file_bench: not built (drop --no-build)"
[[ -x "$anchor" ]] || die "$anchor: not built (drop --no-build)"
if [[ $do_pov -eq 1 ]] && ! command -v povray > /dev/null; then
  die "povray: not installed (scripts/install-deps.sh installs it; --no-pov leaves POV-Ray out)"
fi

# Luz's kernel cache for this run only (the first render of each scene builds its kernels,
# outside the timed renders), and no background builds: the scene's own kernels render.
export LUZ_CACHE_DIR="$work/kernel-cache"
export LUZ_WAIT_FOR_KERNELS=1

# ---- scenes ----------------------------------------------------------------------------------
scene_file() {
  case "$1" in
    bunny) echo "$work/bunny.nff" ;;
    benchy) echo "$work/benchy.nff" ;;
    *) echo "$here/tests/scenes/spd/$1.nff" ;;
  esac
}
make_mesh_nff() {  # name model.obj
  local dst="$work/$1.nff" src="$shared/scenes/models/$2"
  [[ -f "$dst" && "$dst" -nt "$src" ]] && return 0
  [[ -f "$src" ]] || die "$src: not found"
  python3 "$shared/tools/obj2nff.py" "$src" "$dst.tmp" >&2 && mv "$dst.tmp" "$dst"
}
IFS=, read -r -a scene_list <<< "$scenes"
IFS=, read -r -a size_list <<< "$sizes"
for s in "${scene_list[@]}"; do
  case "$s" in
    bunny) make_mesh_nff bunny stanford-bunny.obj ;;
    benchy) make_mesh_nff benchy 3dbenchy.obj ;;
  esac
  [[ -f "$(scene_file "$s")" ]] || die "$s: no such scene ($(scene_file "$s"))"
done

# ---- one run of each tool (output into $raw/TOOL__SCENE__WxH__REP.out) -------------------------
# A failed run stops the script with its output: a wrong figure must not reach the table.
run() {  # tool scene w h rep -- command...
  local file="$raw/$1__$2__$3x$4__$5.out"
  shift 5; shift
  if ! "$@" > "$file" 2>&1; then
    tail -n 20 "$file" >&2
    die "failed: $* (output: $file)"
  fi
}
luz_render() {  # tool scene file w h rep [extra args]
  local tool="$1" name="$2" file="$3" w="$4" h="$5" rep="$6"; shift 6
  run "$tool" "$name" "$w" "$h" "$rep" -- "$luz" render "$file" --stats -o /dev/null --width "$w" --height "$h" --quiet "$@"
}
inproc_render() {  # scene file w h rep: luz_file_bench, the same render in one process (JSON)
  local name="$1" file="$2" w="$3" h="$4" rep="$5"
  run inproc-log "$name" "$w" "$h" "$rep" -- "$file_bench" --file="$name=$file" --size="${w}x$h" \
    --benchmark_out="$raw/inproc__${name}__${w}x${h}__$rep.out" --benchmark_out_format=json
}
anchor_render() {  # tool scene file w h rep mode [extra args]
  local tool="$1" name="$2" file="$3" w="$4" h="$5" rep="$6" mode="$7"; shift 7
  # One timed render after the anchor's own warm-up (Embree's threads and caches): Luz's
  # one-shot render has no warm-up, which is what item 2 of issue 11 is about.
  run "$tool" "$name" "$w" "$h" "$rep" -- "$anchor" --mode "$mode" --cutoff 0 --no-image --reps 1 --warmup 1 \
    --width "$w" --height "$h" "$@" "$file"
}
pov_render() {  # scene file w h rep
  local name="$1" file="$2" w="$3" h="$4" rep="$5" pov="$work/$1.pov"
  [[ -f "$pov" ]] || python3 "$shared/tools/nff2pov.py" --light-intensity spd-readme --ambient spd-readme \
    --ambient-times-kd "$file" "$pov" > /dev/null
  run pov "$name" "$w" "$h" "$rep" -- povray Input_File_Name="$pov" Output_File_Name="$work/$name-pov.png" \
    Width="$w" Height="$h" Antialias=off Display=off Output_File_Type=N File_Gamma=1.0 Work_Threads="$(nproc)"
}

meta() {  # title -> the Markdown header with the machine and the run
  local commit
  commit="$(git -C "$here" rev-parse --short HEAD 2>/dev/null || echo unknown)"
  if git -C "$here" rev-parse HEAD > /dev/null 2>&1 && ! git -C "$here" diff --quiet -- kernels host; then
    commit="$commit (kernels/ or host/ modified)"
  fi
  echo "# $1"
  echo
  [[ $quick -eq 1 ]] && { echo "**A --quick run (small sizes, one round): for checking the script, not figures to quote.**"; echo; }
  echo "Generated by \`scripts/speed-table.sh $args\` on $(date -u '+%Y-%m-%d %H:%M UTC'), commit $commit."
  echo "Best of $reps round(s), Luz and the anchor alternating in each; whole \`luz render\` processes"
  echo "(\`--stats\` render seconds), the anchor's one timed render after one warm-up per process."
  echo
  echo '```'
  lscpu | grep -E '^(Model name|CPU\(s\)|Thread|Core|Socket|Hypervisor)' || true
  echo "PoCL: $(dpkg-query -W -f='${Version}' pocl-opencl-icd 2>/dev/null || echo unknown)," \
       "Luz's device: $(python3 -c 'import json,sys; print(json.loads(sys.stdin.read().splitlines()[-1])["device"])' \
                        < "$(ls "$raw"/luz__* "$raw"/scale-luz__* 2>/dev/null | head -n 1)" 2>/dev/null || echo unknown)"
  echo "Embree: $(dpkg-query -W -f='${Version}' libembree3-3 2>/dev/null || echo unknown)," \
       "POV-Ray: $( (povray --version 2>&1 || true) | grep -m1 -o 'POV-Ray [0-9.]*[0-9]' || echo none)"
  echo "load average (1, 5, 15 min) at the start: $load_start; at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo '```'
}

load_start="$(cut -d' ' -f1-3 /proc/loadavg)"
status=0

# ---- the table ---------------------------------------------------------------------------------
if [[ $do_table -eq 1 ]]; then
  first="${size_list[0]}"
  pw="${first%x*}" ph="${first#*x}"
  echo "== warm-up: each scene's kernels into $LUZ_CACHE_DIR" >&2
  for s in "${scene_list[@]}"; do run warmup "$s" 64 64 0 -- "$luz" render "$(scene_file "$s")" -o /dev/null --width 64 --height 64 --quiet; done
  for rep in $(seq 1 "$reps"); do
    for size in "${size_list[@]}"; do
      w="${size%x*}" h="${size#*x}"
      for s in "${scene_list[@]}"; do
        f="$(scene_file "$s")"
        echo "== round $rep/$reps: $s ${w}x$h" >&2
        luz_render luz "$s" "$f" "$w" "$h" "$rep"
        inproc_render "$s" "$f" "$w" "$h" "$rep"
        anchor_render anchor "$s" "$f" "$w" "$h" "$rep" whitted
        if [[ "$size" == "$first" ]]; then
          anchor_render anchorprim "$s" "$f" "$w" "$h" "$rep" primary --packets
          # Luz's primary-only figure (--luz-primary-args; empty: the column is n/a).
          # shellcheck disable=SC2086
          [[ -n "$luz_primary_args" ]] && luz_render luzprim "$s" "$f" "$w" "$h" "$rep" $luz_primary_args
          if [[ $do_pov -eq 1 && ( "$s" == balls_s4 || "$s" == teapot_s12 ) ]]; then
            pov_render "$s" "$f" "$w" "$h" "$rep"
          fi
        fi
      done
    done
  done
  echo "== errors against the reference (luz verify, $pixels pixels)" >&2
  for size in "${size_list[@]}"; do
    w="${size%x*}" h="${size#*x}"
    for s in "${scene_list[@]}"; do
      # verify exits 3 when a scene is over its thresholds: the figures still go in the table,
      # with the verdict; any other failure stops the script.
      file="$raw/verify__${s}__${w}x${h}__0.out"
      rc=0
      "$luz" verify "$(scene_file "$s")" --width "$w" --height "$h" --pixels "$pixels" > "$file" 2>&1 || rc=$?
      [[ $rc -eq 0 || $rc -eq 3 ]] || { tail -n 20 "$file" >&2; die "luz verify failed on $s (output: $file)"; }
    done
  done
  meta "Speed as a user meets it: \`luz render\` against the Embree anchor" > "$work/meta.md"
  rc=0
  python3 "$here/scripts/speed_table.py" table "$raw" "$work/meta.md" "$out/speed-table.md" "$out/speed-table.csv" || rc=$?
  [[ $rc -eq 0 || $rc -eq 4 ]] || die "making the table failed"
  cat "$out/speed-table.md"
  echo "wrote $out/speed-table.md and $out/speed-table.csv" >&2
  [[ $rc -eq 4 ]] && { echo "speed-table.sh: ray counts of Luz and the anchor disagree (see the table)" >&2; status=4; }
fi

# ---- the scaling run ---------------------------------------------------------------------------
if [[ $do_scaling -eq 1 ]]; then
  if [[ $quick -eq 1 ]]; then img_sizes="64 128 256"; else img_sizes="256 512 1024 2048 4096"; fi
  make_mesh_nff bunny stanford-bunny.obj
  echo "== scaling: image size" >&2
  for s in teapot_s12 bunny; do
    f="$(scene_file "$s")"
    run warmup "$s" 64 64 0 -- "$luz" render "$f" -o /dev/null --width 64 --height 64 --quiet
    for rep in $(seq 1 "$reps"); do
      for n in $img_sizes; do
        echo "== scaling round $rep/$reps: $s ${n}x$n" >&2
        luz_render scale-luz "$s" "$f" "$n" "$n" "$rep"
        anchor_render scale-anchor "$s" "$f" "$n" "$n" "$rep" whitted
      done
    done
  done
  echo "== scaling: scene size (tetra_s4, triangles split 4^k times)" >&2
  n=$([[ $quick -eq 1 ]] && echo 128 || echo 512)
  for k in $(seq 0 "$max_level"); do
    f="$work/tetra_s4-L$k.nff"
    [[ -f "$f" ]] || python3 "$here/scripts/nff_subdivide.py" "$here/tests/scenes/spd/tetra_s4.nff" "$f" "$k" > /dev/null
    tris=$((256 * 4 ** k))
    run warmup "tetra:$tris" 64 64 0 -- "$luz" render "$f" -o /dev/null --width 64 --height 64 --quiet
    for rep in $(seq 1 "$reps"); do
      echo "== scaling round $rep/$reps: tetra_s4 split $k times ($tris triangles)" >&2
      luz_render scale-luz "tetra:$tris" "$f" "$n" "$n" "$rep"
      anchor_render scale-anchor "tetra:$tris" "$f" "$n" "$n" "$rep" whitted
    done
  done
  meta "Scaling: render time against image size and scene size" > "$work/meta-scaling.md"
  python3 "$here/scripts/speed_table.py" scaling "$raw" "$work/meta-scaling.md" "$out/speed-scaling.md" \
    "$out/speed-scaling.csv" "$work/speed-scaling" || die "making the scaling table failed"
  gnuplot -e "pixels='$work/speed-scaling-pixels.dat'; prims='$work/speed-scaling-prims.dat'; out='$out/speed-scaling.png'" \
    "$here/scripts/speed-scaling.gp" || die "gnuplot failed"
  cat "$out/speed-scaling.md"
  echo "wrote $out/speed-scaling.md, .csv and .png" >&2
fi
exit $status
