#!/bin/sh
# Formats every tracked C, C++ and OpenCL C source (.h .cpp .c .cl) with the repository's
# .clang-format, in place. With --check, changes nothing: lists the files whose text would
# change and exits 1 if there is any (0 when the tree is formatted).
#
#   scripts/format.sh           # format the tree (from anywhere inside the checkout)
#   scripts/format.sh --check   # list what differs, for CI or before a commit
#
# CLANG_FORMAT picks the binary (default clang-format-14, the version the tree is formatted
# with: other versions break a few lines differently, so --check would disagree). clang-format
# reads .cl as C++ (it has no OpenCL mode), which is what the kernels' C99-with-vectors needs.
set -eu

clang_format=${CLANG_FORMAT:-clang-format-14}
check=0
case "${1:-}" in
    --check) check=1 ;;
    "") ;;
    *) echo "usage: $0 [--check]" >&2; exit 2 ;;
esac

if ! command -v "$clang_format" >/dev/null 2>&1; then
    echo "$0: $clang_format not found (set CLANG_FORMAT to the clang-format to use)" >&2
    exit 2
fi

cd "$(git rev-parse --show-toplevel)"
differ=0
# Tracked files only: build folders and scratch files are not the tree's. No file name in the
# tree has a space or a newline (git ls-files -z would be needed otherwise).
for f in $(git ls-files -- '*.h' '*.cpp' '*.c' '*.cl'); do
    if [ "$check" -eq 1 ]; then
        # --assume-filename keeps the include sorting's main-header rule, which goes by name
        if ! "$clang_format" --style=file --assume-filename="$f" <"$f" | cmp -s - "$f"; then
            echo "$f"
            differ=1
        fi
    else
        "$clang_format" --style=file -i "$f"
    fi
done
exit "$differ"
