#!/usr/bin/env python3
"""Checks that each instruction set's object files share no linkable symbol with other code.

usage: check_isa_symbols.py OBJECT...   (objects not named *_baseline, *_avx2 or *_avx512 are
ignored; exit 0 when clean, 1 with one line per symbol)

Kernels built with -march=x86-64-v4 must not define an external or weak symbol that another
translation unit may define too (an inline function or template of Eigen or the standard
library): the linker keeps one copy of such a symbol for the whole program, and if it keeps the
AVX-512 one, the baseline path runs AVX-512 instructions. So every global or weak symbol an ISA
object defines must carry that ISA's name (its namespace, its renamed Eigen or its table).
"""
import re
import subprocess
import sys
from pathlib import Path

ISA = re.compile(r"_(baseline|avx2|avx512)\.cpp\.o(bj)?$")


def foreign_symbols(obj, isa):
    """Demangled global or weak symbols that `obj` defines without the ISA's name."""
    out = subprocess.run(["nm", "-g", "-C", "--defined-only", obj], check=True,
                         capture_output=True, text=True).stdout
    return foreign_in_listing(out, isa)


def foreign_in_listing(out, isa):
    """The names in `nm -g -C --defined-only` output `out` that do not carry `isa`."""
    bad = []
    for line in out.splitlines():
        parts = line.split(maxsplit=2)
        if len(parts) < 3:
            continue
        name = parts[2]
        # The exception personality's pointer is data the compiler emits in every C++ object.
        if name.startswith("DW.ref.__gxx_personality"):
            continue
        if isa not in name.lower():
            bad.append(name)
    return bad


def main():
    objects = [a for a in sys.argv[1:] if ISA.search(a)]
    if not objects:
        print("no instruction-set object file among the arguments")
        return 1
    problems = []
    for obj in objects:
        isa = ISA.search(obj).group(1)
        for name in foreign_symbols(obj, isa):
            problems.append(f"{Path(obj).name}: defines {name}")
    for p in problems:
        print(p)
    print(f"{len(problems)} shared symbols in instruction-set objects" if problems else
          f"{len(objects)} instruction-set objects define only their own symbols")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
