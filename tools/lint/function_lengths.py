#!/usr/bin/env python3
"""Functions longer than a limit in C++ sources: the project's "a function holds one idea" rule.

    tools/lint/function_lengths.py [--max N] [ROOT]

Lists every function body (a brace block opened after a parameter list, a constructor's
initializer list, or `const`/`noexcept`/`override`/a trailing return type) of more than N lines
(default 80, counting the opening and the closing line) in the .cc and .h files under ROOT
(default: the repository), outside tests/, build trees and hidden folders; exits 1 if there
is one, 0 otherwise, 2 on bad arguments. Comments and string literals are blanked first, so a
brace in either never counts. A heuristic, not a parser: it reads text, not a syntax tree.
"""
import argparse
import os
import re
import sys

SIGNATURE = re.compile(
    r"\)\s*(const\s*)?(noexcept\s*)?(override\s*)?(final\s*)?(->\s*[\w:<>,\s*&]+)?\{\s*$")
CONTROL = re.compile(r"^\s*(if|for|while|switch|catch|else|do)\b|\b(if|for|while|switch|catch)\s*\(")
SKIPPED_DIRS = {"tests", "build", "third_party"}


def blank_comments_and_strings(text):
    """The text with comments, string and character literals replaced by spaces (newlines kept)."""
    pattern = re.compile(r'//[^\n]*|/\*.*?\*/|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'', re.S)
    return pattern.sub(lambda m: re.sub(r"[^\n]", " ", m.group(0)), text)


def long_functions(path, limit):
    """(first line, length, signature text) of each function in `path` longer than `limit`."""
    with open(path, encoding="utf-8", errors="replace") as f:
        original = f.read().split("\n")
    lines = blank_comments_and_strings("\n".join(original)).split("\n")
    found, i = [], 0
    while i < len(lines):
        line = lines[i]
        if not SIGNATURE.search(line) or CONTROL.search(line) or "]" in line.split("(")[0]:
            i += 1
            continue
        depth, j = 0, i
        while j < len(lines):
            depth += lines[j].count("{") - lines[j].count("}")
            if depth <= 0:
                break
            j += 1
        length = j - i + 1
        if length > limit:
            k = i
            while k > 0 and "(" not in lines[k]:
                k -= 1
            found.append((i + 1, length, original[k].strip()))
        i += 1
    return found


def sources(root):
    for dirpath, dirnames, filenames in os.walk(root):
        rel = os.path.relpath(dirpath, root)
        dirnames[:] = sorted(d for d in dirnames if not d.startswith(".") and
                             not (rel == "." and (d in SKIPPED_DIRS or d.startswith("build"))))
        for name in sorted(filenames):
            if name.endswith((".cc", ".h")):
                yield os.path.join(dirpath, name)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--max", type=int, default=80, help="longest allowed function (lines)")
    parser.add_argument("root", nargs="?",
                        default=os.path.dirname(os.path.dirname(os.path.dirname(
                            os.path.abspath(__file__)))))
    args = parser.parse_args(argv)
    if args.max < 1:
        parser.error(f"--max must be at least 1, got {args.max}")
    if not os.path.isdir(args.root):
        parser.error(f"ROOT must be a folder, got '{args.root}'")
    offenders = []
    for path in sources(args.root):
        for line, length, signature in long_functions(path, args.max):
            offenders.append(f"{os.path.relpath(path, args.root)}:{line}: {length} lines: {signature[:90]}")
    for o in offenders:
        print(o)
    if offenders:
        print(f"function_lengths: {len(offenders)} function(s) over {args.max} lines", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
