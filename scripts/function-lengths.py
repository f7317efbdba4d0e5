#!/usr/bin/env python3
"""Lists the top-level functions longer than a limit (signature line to closing brace).

    scripts/function-lengths.py 60 kernels/**/*.h kernels/luz.cl

For the kernels, whose functions are all at file level (issue 15: short functions with one job);
comments and preprocessor lines at file level are passed over. Members of C++ classes and
functions inside namespaces are not seen: for host/ use ctags.
"""
import re
import sys


def strip_comments(line, in_comment):
    out, j = "", 0
    while j < len(line):
        if in_comment:
            k = line.find("*/", j)
            if k < 0:
                return out, True
            in_comment, j = False, k + 2
        elif line.startswith("//", j):
            break
        elif line.startswith("/*", j):
            in_comment, j = True, j + 2
        else:
            out += line[j]
            j += 1
    return out, in_comment


def long_functions(path, limit):
    src = open(path, encoding="utf-8").read().split("\n")
    depth, sig, is_function, name, in_comment = 0, None, False, None, False
    for i, line in enumerate(src):
        code, in_comment = strip_comments(line, in_comment)
        text = code.strip()
        if depth == 0 and text.startswith("#"):
            continue
        if depth == 0 and sig is None and text and not text.startswith("}"):
            sig = i
        for c in code:
            if c == "{":
                if depth == 0:
                    head = " ".join(src[sig : i + 1]) if sig is not None else line
                    names = re.findall(r"(\w+)\s*\(", head)
                    name = names[0] if names else None
                    is_function = ("(" in head and not re.match(r"\s*(typedef\s+)?(struct|union|enum)\b", head)
                                   and "=" not in head.split("(")[0])
                depth += 1
            elif c == "}":
                depth -= 1
                if depth == 0:
                    n = i - sig + 1
                    if is_function and n > limit:
                        yield n, sig + 1, name
                    sig = None
        if depth == 0 and text.endswith(";"):
            sig = None


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    limit = int(sys.argv[1])
    for path in sys.argv[2:]:
        for n, line, name in long_functions(path, limit):
            print(f"{n:4d} {path}:{line} {name}")


if __name__ == "__main__":
    main()
