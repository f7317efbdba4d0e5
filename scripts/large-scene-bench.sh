#!/usr/bin/env bash
# The large-scene table of issue 17 (docs/bench.md): N copies of 3dbenchy (225,143 triangles
# each) on a plane, rendered at 640x480 with --stats, one process per scene, in two forms:
#   flat       every copy's triangles baked into world space ("instancing": false)
#   instanced  the mesh defined once in "meshes" and drawn by N "instance" objects
#
#   [FORMS="flat instanced"] scripts/large-scene-bench.sh [BUILD_DIR] [COPIES ...]   (default: build 1 16)
#
# Writes the scenes to BUILD_DIR/large-scene-N[-instanced].json and prints one Markdown row per
# scene: load s, BVH s, BVH Mprims/s (of the triangles the BVHs are built over: one copy's for
# the instanced form), render s (the --stats seconds), the whole process's wall seconds, its
# user + sys CPU seconds and peak RSS (GNU time). The first run of a new feature set builds its
# kernels (--wait-for-kernels): run twice and take the second for warm figures.
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
shift || true
copies=("$@")
[ ${#copies[@]} -gt 0 ] || copies=(1 16)
read -r -a forms <<< "${FORMS:-flat instanced}"
model="$(realpath "$here/../shared/scenes/models/3dbenchy.obj" 2>/dev/null || true)"
[ -f "$model" ] || { echo "large-scene-bench.sh: 3dbenchy.obj not found at ../shared/scenes/models/" >&2; exit 1; }
[ -x "$build/luz" ] || { echo "large-scene-bench.sh: $build/luz not built" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "large-scene-bench.sh: needs GNU time (/usr/bin/time)" >&2; exit 1; }

# One scene: an S×S grid (S = ceil(sqrt(N))) of benchies stood upright (the model is Z-up,
# 60×31×48 mm), 70 mm apart along X and 40 mm along Z, on a floor plane, seen from the front
# and above, framed to the grid.
make_scene() {
    local n="$1" form="$2" out="$3"
    python3 - "$n" "$model" "$form" > "$out" <<'PY'
import json, math, sys
n, model, form = int(sys.argv[1]), sys.argv[2], sys.argv[3]
side = math.ceil(math.sqrt(n))
objects = [{"type": "plane", "point": [0, 0, 0], "normal": [0, 1, 0], "material": "floor"}]
for i in range(n):
    x, z = (i % side - (side - 1) / 2) * 70.0, (i // side - (side - 1) / 2) * 40.0
    placement = {"transform": {"rotate": [-90, 0, 0], "translate": [x, 24.0, z]}}
    if form == "instanced":
        objects.append({"type": "instance", "mesh": "benchy", **placement})
    else:
        objects.append({"type": "mesh", "obj": model, "material": "hull", **placement})
r = max(60.0, side * 45.0)
extra = ({"meshes": {"benchy": {"obj": model, "material": "hull"}}} if form == "instanced"
         else {"instancing": False})
print(json.dumps({**extra,
    "camera": {"eye": [0.35 * r, 1.3 * r, 1.9 * r], "look_at": [0, 10, 0], "fov": 40, "width": 640, "height": 480},
    "background": [0.6, 0.7, 0.9], "ambient": 0.1,
    "lights": [{"type": "point", "position": [2 * r, 4 * r, 3 * r], "intensity": 0.8},
               {"type": "directional", "direction": [-1, -2, -1], "intensity": 0.4}],
    "materials": {"floor": {"kd": [0.6, 0.6, 0.55]}, "hull": {"kd": [0.8, 0.35, 0.2], "ks": 0.3, "ns": 40}},
    "objects": objects}, indent=1))
PY
}

echo "| copies | form | triangles drawn | load s | parse s | BVH s | BVH Mprims/s | upload s | render s | whole process s | CPU s | peak RSS | rays |"
echo "|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for n in "${copies[@]}"; do
  for form in "${forms[@]}"; do
    case "$form" in flat) scene="$build/large-scene-$n.json" ;; instanced) scene="$build/large-scene-$n-instanced.json" ;;
        *) echo "large-scene-bench.sh: FORMS takes flat and instanced, not $form" >&2; exit 1 ;; esac
    make_scene "$n" "$form" "$scene"
    log="$(mktemp)"
    stats="$(/usr/bin/time -f '%e %U %S %M' -o "$log" "$build/luz" render "$scene" --stats --quiet --wait-for-kernels -o /dev/null | tail -n 1)"
    read -r wall user sys rss_kb < "$log"
    rm -f "$log"
    python3 - "$n" "$form" "$wall" "$user" "$sys" "$rss_kb" "$stats" <<'PY'
import json, sys
n, form, wall, user, sys_s, rss_kb, stats = (int(sys.argv[1]), sys.argv[2], float(sys.argv[3]), float(sys.argv[4]),
                                             float(sys.argv[5]), int(sys.argv[6]), json.loads(sys.argv[7]))
s = stats["seconds"]
tris = 225143 * n
built = 225143 if form == "instanced" else tris  # the triangles the BVHs are built over
get = lambda k: s.get(k, float("nan"))
print(f"| {n} | {form} | {tris / 1e6:.2f} M | {get('load'):.2f} | {get('parse'):.2f} | {get('bvh'):.2f} | "
      f"{built / 1e6 / get('bvh'):.2f} | {get('upload'):.2f} | {get('render'):.2f} | {wall:.1f} | {user + sys_s:.1f} | "
      f"{rss_kb / 1e6:.2f} GB | {stats['rays']['total']} |")
PY
  done
done
