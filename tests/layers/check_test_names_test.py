#!/usr/bin/env python3
"""The test-name check on made-up test files: a ';' in a name, also across string pieces, is
found; commas and a ';' after the name are not."""
import shutil
import sys
import tempfile
from pathlib import Path

import check_test_names


def problems(text):
    root = Path(tempfile.mkdtemp(prefix="ks_names_"))
    try:
        (root / "tests").mkdir()
        (root / "tests" / "a_test.cpp").write_text(text)
        return check_test_names.check(root)
    finally:
        shutil.rmtree(root)


cases = [
    ("a ';' in a name", 'TEST_CASE("cut; here") {}\n', 1),
    ("a ';' in a later piece", 'TEST_CASE("first "\n          "then; cut") {}\n', 1),
    ("commas are fine", 'TEST_CASE("a, b, c") {}\n', 0),
    ("a ';' after the name", 'TEST_CASE("fine") { int x = 1; }\n', 0),
]
ok = True
for name, text, count in cases:
    found = problems(text)
    good = len(found) == count
    ok &= good
    print(("ok   " if good else "FAIL ") + name + ("" if good else f": {found}"))
sys.exit(0 if ok else 1)
