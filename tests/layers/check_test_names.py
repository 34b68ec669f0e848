#!/usr/bin/env python3
"""Checks that every doctest case name survives CTest's discovery.

usage: check_test_names.py ROOT   (exit 0 when clean; 1 with one line per bad name)

doctest_discover_tests reads the names back as a CMake list, so a ';' splits a name in two
and CTest then runs a filter that matches no case, which passes without checking anything.
"""
import re
import sys
from pathlib import Path

from source_tree import report, source_files

TEST_CASE = re.compile(r'TEST_CASE\(\s*((?:"(?:[^"\\]|\\.)*"\s*)+)')


def check(root):
    problems = []
    for rel, text in source_files(root, ("tests",)):
        for m in TEST_CASE.finditer(text):
            name = "".join(re.findall(r'"((?:[^"\\]|\\.)*)"', m.group(1)))
            if ";" in name:
                line = text.count("\n", 0, m.start()) + 1
                problems.append(f"{rel}:{line}: the test name has a ';': {name}")
    return problems


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    return report(check(Path(sys.argv[1])), "test name(s) that CTest would cut",
                  "every test name reaches CTest whole")


if __name__ == "__main__":
    sys.exit(main())
