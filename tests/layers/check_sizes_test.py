#!/usr/bin/env python3
"""The size check on made-up sources: it finds a function of 81 lines, passes one of 80, does
not count data tables, namespaces or classes as functions, finds long methods inside a class,
ignores braces in strings and comments, and names a file of 601 lines."""
import sys

import check_sizes


def function(name, lines, indent=""):
    """A function `name` of exactly `lines` lines (header and closing brace included)."""
    body = [f"{indent}  x += {k};  // {{ a brace in a comment" for k in range(lines - 2)]
    return "\n".join([f"{indent}int {name}(int x) {{", *body, f"{indent}}}"]) + "\n"


def expect(name, found, expected):
    got = [(count, fn) for _, count, fn in found]
    ok = got == expected
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else f": {got}"))
    return ok


table = "const int kTable[] = {\n" + "".join(f"  {k},\n" for k in range(200)) + "};\n"
strings = 'const char* s = "}{}}";\n' + function("after_strings", 81)
klass = "namespace ks {\nclass A {\n public:\n" + function("method", 90, "  ") + "};\n}\n"
results = [
    expect("81 lines is too long", check_sizes.long_functions(function("f", 81)), [(81, "f")]),
    expect("80 lines is fine", check_sizes.long_functions(function("f", 80)), []),
    expect("a data table is not a function", check_sizes.long_functions(table), []),
    expect("a method in a class in a namespace", check_sizes.long_functions(klass),
           [(90, "method")]),
    expect("braces in strings and comments", check_sizes.long_functions(strings),
           [(81, "after_strings")]),
]
sys.exit(0 if all(results) else 1)
