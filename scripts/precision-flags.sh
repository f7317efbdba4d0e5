#!/usr/bin/env bash
# Which scenes the feature analysis gives spheres or triangles in double (docs/error-bounds.md):
# `luz info`'s precision line for every scene file in scenes/, tests/scenes/ and ../shared/scenes/
# (when there), and for any extra files given (e.g. build/large-scene-16.json from
# scripts/large-scene-bench.sh). Prints one line per scene, "float" or what is in double; exits 1
# if some scene it was told must stay float (MUST_STAY_FLOAT=1, the default) is flagged, except
# the hard cases made to be (tests/scenes/hard/ground-*).
#
#   scripts/precision-flags.sh [BUILD_DIR] [EXTRA_SCENE ...]
set -uo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${1:-$here/build}"
shift || true
[ -x "$build/luz" ] || { echo "precision-flags.sh: $build/luz not built" >&2; exit 1; }
files=()
for dir in "$here/scenes" "$here/tests/scenes" "$here/../shared/scenes"; do
    [ -d "$dir" ] || continue
    while IFS= read -r f; do files+=("$f"); done < <(find "$dir" -type f \( -name '*.json' -o -name '*.nff' -o -name '*.obj' \) | sort)
done
files+=("$@")
status=0
for f in "${files[@]}"; do
    line="$("$build/luz" info "$f" 2>&1 | grep -m1 'precision:')"
    if [ -z "$line" ]; then
        printf '%s: (not loaded: %s)\n' "$f" "$("$build/luz" info "$f" 2>&1 | head -1)"
        continue
    fi
    case "$line" in
    *"in double"*)
        printf '%s: DOUBLE %s\n' "$f" "${line#*precision: }"
        case "$f" in */tests/scenes/hard/ground-*) ;; *) status=1 ;; esac ;;
    *) printf '%s: float\n' "$f" ;;
    esac
done
exit $status
