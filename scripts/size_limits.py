#!/usr/bin/env python3
"""Lists the source files over 600 lines and the functions over 80 lines (the limits of
docs/STYLE's house rules; data tables are initialisers, not functions, so they never count).

usage: scripts/size_limits.py [FOLDER...]   (default: core)
Exits 1 when anything is listed. A brace-matching scan, not a parser: comments and string
literals are blanked first, and a block counts as a function when its head has a parameter
list and is not a control statement, a type or an initialiser."""
import re, sys, pathlib

def strip(text):
    # Blank out comments and string/char literals, keeping newlines.
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith('//', i):
            j = text.find('\n', i); j = n if j < 0 else j
            out.append(' ' * (j - i)); i = j
        elif text.startswith('/*', i):
            j = text.find('*/', i + 2); j = n if j < 0 else j + 2
            out.append(re.sub(r'[^\n]', ' ', text[i:j])); i = j
        elif c in '"\'':
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == '\\' else 1
            out.append(' ' * (j + 1 - i)); i = j + 1
        else:
            out.append(c); i += 1
    return ''.join(out)

CONTROL = re.compile(r'^\s*(if|for|while|switch|catch|do|else)\b')
TYPES = re.compile(r'\b(namespace|class|struct|enum|union)\b')

def functions(path):
    text = strip(path.read_text(errors='ignore'))
    results, stack, head_start = [], [], 0
    for i, c in enumerate(text):
        if c in ';{}':
            if c == '{':
                head = text[head_start:i]
                is_func = (')' in head and not CONTROL.search(head) and not TYPES.search(head.split('(')[0])
                           and not any(s[1] for s in stack) and '=' not in head.split('(')[0])
                stack.append((i, is_func, head, head_start))
            elif c == '}' and stack:
                start, is_func, head, hs = stack.pop()
                if is_func:
                    line0 = text.count('\n', 0, hs + len(head) - len(head.lstrip()))
                    line1 = text.count('\n', 0, i)
                    name = re.findall(r'([\w:~]+)\s*\(', head)
                    results.append((line1 - line0 + 1, line0 + 1, name[0] if name else '?'))
            head_start = i + 1
    return results

limit_f, limit_l = 80, 600
found = False
for root in sys.argv[1:] or ['core']:
    for p in sorted(pathlib.Path(root).rglob('*')):
        if p.suffix not in ('.h', '.cpp'):
            continue
        lines = p.read_text(errors='ignore').count('\n')
        if lines > limit_l:
            print(f'{p}: {lines} lines')
            found = True
        for length, line, name in functions(p):
            if length > limit_f:
                print(f'{p}:{line}: {name} is {length} lines')
                found = True
sys.exit(1 if found else 0)
