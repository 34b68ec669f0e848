#!/usr/bin/env python3
"""Checks every #include of the project against the module order of core/LAYERS.md.

usage: check_layers.py ROOT   (exit 0 when clean; 1 with one line per violation)

A file's module is its folder under core/ (core/motion/clip.h is 'motion'), its program under
app/ ('app/cli', 'app/desktop') or its top-level folder (render, ui). It may include its own module and modules on earlier layers only.
"""
import re
import sys
from pathlib import Path

from source_tree import report, source_files

LAYER_LINE = re.compile(r"^\s*(\d+)\.\s+([a-z_/]+(?:\s*,\s*[a-z_/]+)*)\s*$")
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
TOP_LEVEL = ("render", "ui", "app")
# System headers a module may not include: (module prefix, header prefix, why).
FORBIDDEN = [("core", "glad/", "GL"), ("core", "GLFW/", "GLFW"), ("core", "imgui", "ImGui"),
             ("core", "backends/imgui", "ImGui"), ("render", "imgui", "ImGui")]


def read_layers(layers_md):
    """Module name -> layer number, from the numbered list of LAYERS.md."""
    layers = {}
    for line in layers_md.read_text().splitlines():
        m = LAYER_LINE.match(line)
        if m:
            for name in m.group(2).split(","):
                layers[name.strip()] = int(m.group(1))
    if not layers:
        raise SystemExit(f"{layers_md}: no numbered list of layers")
    return layers


def module_of(rel):
    """The module of a path relative to the root ('core/motion/clip.h' -> 'motion'), or None."""
    parts = Path(rel).parts
    if len(parts) >= 3 and parts[0] == "core":
        return parts[1]
    if len(parts) >= 3 and parts[0] == "app":
        return "app/" + parts[1]
    if len(parts) >= 2 and parts[0] in TOP_LEVEL:
        return parts[0]
    return None


def check(root):
    layers = read_layers(root / "core" / "LAYERS.md")
    problems = []
    for rel, text in source_files(root, ("core",) + TOP_LEVEL):
        own = module_of(rel)
        if own is None:
            continue
        if own not in layers:
            problems.append(f"{rel}: module '{own}' is not in core/LAYERS.md")
            continue
        for number, line in enumerate(text.splitlines(), 1):
            m = INCLUDE.match(line)
            if not m:
                continue
            where = f"{rel}:{number}"
            header = m.group(2)
            if m.group(1) == "<":
                for prefix, system, what in FORBIDDEN:
                    if rel.startswith(prefix + "/") and header.startswith(system):
                        problems.append(f"{where}: {prefix}/ includes {what} (<{header}>)")
                continue
            target = module_of(header)
            if target is None or target == own:
                continue
            if target not in layers:
                problems.append(f"{where}: includes {header} of unknown module '{target}'")
            elif layers[target] > layers[own]:
                problems.append(f"{where}: upward include: {own} (layer {layers[own]}) "
                                f"includes {header} ({target}, layer {layers[target]})")
            elif layers[target] == layers[own]:
                problems.append(f"{where}: sideways include: {own} includes {header} "
                                f"({target}, the same layer {layers[own]})")
    return problems


def main():
    if len(sys.argv) != 2:
        raise SystemExit(__doc__)
    return report(check(Path(sys.argv[1])), "include(s) break the order of core/LAYERS.md",
                  "every include follows core/LAYERS.md")


if __name__ == "__main__":
    sys.exit(main())
