#!/usr/bin/env python3
"""The layering check on small made-up trees: it passes a clean one and names each kind of
violation (upward, sideways, GL or ImGui in core, ImGui in render, an undeclared module)."""
import shutil
import sys
import tempfile
from pathlib import Path

import check_layers

LAYERS_MD = Path(__file__).resolve().parents[2] / "core" / "LAYERS.md"


def tree(files):
    """A temporary root holding the real LAYERS.md and `files` (path -> text)."""
    root = Path(tempfile.mkdtemp(prefix="ks_layers_"))
    (root / "core").mkdir()
    shutil.copy(LAYERS_MD, root / "core" / "LAYERS.md")
    for rel, text in files.items():
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_text(text)
    return root


def problems(files):
    root = tree(files)
    try:
        return check_layers.check(root)
    finally:
        shutil.rmtree(root)


def expect(name, found, *words):
    ok = len(found) == 1 and all(w in found[0] for w in words) if words else not found
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else f": {found}"))
    return ok


CLEAN = {
    "core/motion/clip.h": '#include "core/base/result.h"\n#include "core/motion/skeleton.h"\n',
    "core/io/cache.cpp": '#include <vector>\n#include "core/analysis/candidates.h"\n',
    "ui/panel.cpp": '#include <imgui.h>\n#include "render/camera.h"\n#include "core/io/x.h"\n',
    "app/desktop/main.cpp": '#include "ui/panel.h"\n',
}
results = [
    expect("a clean tree passes", problems(CLEAN)),
    expect("upward: motion includes io",
           problems({**CLEAN, "core/motion/bvh.cpp": '#include "core/io/read_file.h"\n'}),
           "core/motion/bvh.cpp:1", "upward", "core/io/read_file.h"),
    expect("sideways: motion includes audio",
           problems({"core/motion/a.h": '  #  include "core/audio/beats.h"\n'}), "sideways"),
    expect("upward from core to ui",
           problems({"core/graph/g.cpp": '#include "ui/graph_panel.h"\n'}), "upward", "ui"),
    expect("GL in core", problems({"core/graph/g.cpp": "#include <glad/gl.h>\n"}), "GL"),
    expect("ImGui in core", problems({"core/eval/e.cpp": "#include <imgui.h>\n"}), "ImGui"),
    expect("ImGui in render", problems({"render/r.cpp": "#include <imgui.h>\n"}), "ImGui"),
    expect("render includes ui",
           problems({"render/r.cpp": '#include "ui/panel.h"\n'}), "upward", "render/r.cpp:1"),
    expect("sideways: the command line includes the desktop program",
           problems({"app/cli/x.cpp": '#include "app/desktop/app.h"\n'}), "sideways"),
    expect("an undeclared module",
           problems({"core/misc/m.cpp": '#include "core/base/result.h"\n'}), "not in"),
]
sys.exit(0 if all(results) else 1)
