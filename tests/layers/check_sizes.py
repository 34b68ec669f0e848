#!/usr/bin/env python3
"""Checks that no source file is over 600 lines and no function over 80 lines.

usage: check_sizes.py ROOT   (exit 0 when clean; 1 with one line per file or function)

Functions are found by their braces: a block opened outside any function whose header (the
text since the previous ';', '{' or '}') has a parameter list and is not a namespace, class,
struct, union, enum or initialiser. A function's length counts from its header's first line to
its closing brace. Tables of data are not functions, so they are not counted.
"""
import re
import sys
from pathlib import Path

from source_tree import report, source_files

FOLDERS = ("core", "render", "ui", "app", "tests", "benchmarks")
MAX_FILE_LINES = 600
MAX_FUNCTION_LINES = 80
NOT_FUNCTION = re.compile(r"^\s*(template\s*<.*>\s*)?(namespace|class|struct|union|enum)\b|=\s*$")
STRING = re.compile(r'R"(?P<d>[^(]*)\((?:.|\n)*?\)(?P=d)"|"(?:\\.|[^"\\\n])*"|\'(?:\\.|[^\'\\\n])*\'')
COMMENT = re.compile(r"//[^\n]*|/\*(?:.|\n)*?\*/")
ACCESS = re.compile(r"\b(?:public|private|protected)\s*:(?!:)")


def blank(match):
    """The match with everything but its newlines turned into spaces (keeps line numbers)."""
    return re.sub(r"[^\n]", " ", match.group(0))


def code_only(text):
    """Source with comments, strings and preprocessor lines blanked out."""
    text = re.sub(r"(?m)^\s*#.*$", lambda m: " " * len(m.group(0)), text)
    pattern = re.compile(f"{COMMENT.pattern}|{STRING.pattern}")
    return pattern.sub(blank, text)


def long_functions(text):
    """(first line, line count, header) of every function longer than the limit."""
    code = code_only(text)
    found = []
    depth = 0
    function_depth = None  # brace depth at which the current function's body opened
    header_start = 0
    start_line = 0
    for i, ch in enumerate(code):
        if ch in ";{}" and function_depth is None and ch != "{":
            header_start = i + 1
        if ch == "{":
            if function_depth is None:
                header = code[header_start:i]
                access = list(ACCESS.finditer(header))
                if access:  # "public:" before a method belongs to the class, not the method
                    header_start += access[-1].end()
                    header = code[header_start:i]
                if "(" in header and ")" in header and not NOT_FUNCTION.search(header):
                    function_depth = depth
                    first = header_start + len(header) - len(header.lstrip())
                    start_line = code.count("\n", 0, first) + 1
                else:
                    header_start = i + 1
            depth += 1
        elif ch == "}":
            depth -= 1
            if function_depth is not None and depth == function_depth:
                end_line = code.count("\n", 0, i) + 1
                if end_line - start_line + 1 > MAX_FUNCTION_LINES:
                    name = " ".join(code[header_start:].split("(")[0].split()[-1:])
                    found.append((start_line, end_line - start_line + 1, name))
                function_depth = None
                header_start = i + 1
    return found


def check(root):
    problems = []
    for rel, text in source_files(root, FOLDERS):
        lines = text.count("\n")
        if lines > MAX_FILE_LINES:
            problems.append(f"{rel}: {lines} lines (at most {MAX_FILE_LINES})")
        for line, count, name in long_functions(text):
            problems.append(f"{rel}:{line}: {name} is {count} lines (at most "
                            f"{MAX_FUNCTION_LINES})")
    return problems


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    return report(check(Path(sys.argv[1])), "file(s) or function(s) over the limits",
                  "every file and function is within the limits")


if __name__ == "__main__":
    sys.exit(main())
