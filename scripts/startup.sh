#!/usr/bin/env bash
# The fixed costs of a one-shot `luz render`, whole process (docs/bench.md, "Start-up"):
#   1. warm caches: the default scene at 64x64 to PNG and to /dev/null, hyperfine, median of 30
#      (and the same with OLD_LUZ, another build's luz, in the same hyperfine run);
#   2. the first render of a new feature set (SCENE, default seed/02-diffuse) with fresh caches:
#      nothing cached; only the universal kernel cached (what building luz leaves); the time until
#      the background build has stored the scene's own kernels; the next render;
#   3. the delay from the start to the "building the kernels" line, fresh caches, per scene.
# Fresh caches are temporary folders (LUZ_CACHE_DIR, POCL_CACHE_DIR): the user's stay as they are.
# Usage: scripts/startup.sh [BUILD_DIR] [OLD_LUZ]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$root/build}"
old="${2:-}"
luz="$build/luz"
command -v hyperfine >/dev/null || { echo "startup.sh: needs hyperfine (apt-get install hyperfine)" >&2; exit 1; }
[[ -x "$luz" ]] || { echo "startup.sh: no $luz (build first)" >&2; exit 1; }
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"

echo "== 1. warm, default scene 64x64 (hyperfine -N, 30 runs after 5 warm-ups; median)"
runs=("$luz render -o $tmp/new.png --width 64 --height 64 -q" "$luz render -o /dev/null --width 64 --height 64 -q")
if [[ -n "$old" ]]; then
  runs+=("$old render -o $tmp/old.png --width 64 --height 64 -q" "$old render -o /dev/null --width 64 --height 64 -q")
fi
hyperfine -N -w 5 -r 30 --export-json "$tmp/warm.json" "${runs[@]}" >/dev/null
python3 - "$tmp/warm.json" <<'EOF'
import json, sys
for r in json.load(open(sys.argv[1]))["results"]:
    print(f"  median {r['median'] * 1e3:6.1f} ms, min {r['min'] * 1e3:6.1f}, CPU {(r['user'] + r['system']) * 1e3:6.1f} ms | {r['command']}")
EOF

fresh() {  # fresh caches in $tmp/$1, exported
  rm -rf "$tmp/$1"
  mkdir -p "$tmp/$1/luz" "$tmp/$1/pocl"
  export LUZ_CACHE_DIR="$tmp/$1/luz" POCL_CACHE_DIR="$tmp/$1/pocl"
}
timed() {  # timed LABEL ARGS...: whole-process wall and CPU
  local label="$1"
  shift
  /usr/bin/time -f "  %e s wall, %U+%S s CPU | $label" "$@" 2>&1 >/dev/null | grep -v '^building\|^note\|^rendered\|^wrote'
}
scene="${SCENE:-$root/scenes/seed/02-diffuse.json}"
echo "== 2. first render of $(basename "$scene"), fresh caches"
fresh nothing
LUZ_WAIT_FOR_KERNELS=1 timed "nothing cached (the scene's own kernels built first)" "$luz" render "$scene" -o /dev/null
if [[ -n "$old" ]]; then
  fresh old
  timed "nothing cached, OLD_LUZ" "$old" render "$scene" -o /dev/null
fi
fresh universal
"$luz" render --universal --width 8 --height 8 -o /dev/null --quiet  # what the luz target's post-build step does
start=$(date +%s%N)
timed "only the universal kernel cached" "$luz" render "$scene" -o /dev/null
while compgen -G "$LUZ_CACHE_DIR/*.building" >/dev/null; do sleep 0.05; done
echo "  the scene's own kernels stored $((($(date +%s%N) - start) / 1000000)) ms after that render started (background, nice 10)"
timed "the next render" "$luz" render "$scene" -o /dev/null

echo "== 3. delay to the 'building the kernels' line, fresh caches (median of 5)"
for s in "" "$root/scenes/seed/13-textures.json" "$root/tests/scenes/spd/teapot_s12.nff"; do
  delays=()
  for _ in 1 2 3 4 5; do
    fresh delay
    start=$(date +%s%N)
    exec 3< <(LUZ_WAIT_FOR_KERNELS=1 exec "$luz" render $s -o /dev/null 2>&1 >/dev/null)
    pid=$!
    read -r line <&3
    delays+=($((($(date +%s%N) - start) / 1000000)))
    kill "$pid" 2>/dev/null || true  # the build itself is not what is measured here
    exec 3<&-
    [[ "$line" == building* ]] || { echo "startup.sh: expected the building line, got: $line" >&2; exit 1; }
  done
  echo "  $(printf '%s\n' "${delays[@]}" | sort -n | sed -n 3p) ms | ${s:-the default scene}"
done
