#!/usr/bin/env python3
"""Tests of the architecture test: on a copy of the source tree, check_layers.py passes, and fails
naming the file, line and layers when a deliberate violation is added (an upward include, the
plugin including natural-coordinate code, natural_coords naming Simbody, a README table that
disagrees). Without these, a checker that never fails would look like a passing architecture."""
import pathlib
import shutil
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
CHECK = HERE / "check_layers.py"


def copy_tree(dst):
    for p in ROOT.rglob("*"):
        rel = p.relative_to(ROOT)
        top = rel.parts[0]
        if top.startswith("build") or top == ".git" or not p.is_file():
            continue
        if p.suffix in (".h", ".hpp", ".cpp") or rel.as_posix() in ("cmake/layers.txt", "README.md"):
            (dst / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy(p, dst / rel)


def run(root):
    r = subprocess.run([sys.executable, str(CHECK), "--root", str(root)], capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def append(path, text):
    with open(path, "a") as f:
        f.write(text)


failures = []
checks = 0


def expect(cond, what, out):
    global checks
    checks += 1
    if not cond:
        failures.append(f"{what}\n--- output ---\n{out}")


with tempfile.TemporaryDirectory() as tmp:
    base = pathlib.Path(tmp) / "clean"
    copy_tree(base)
    code, out = run(base)
    expect(code == 0, "the unchanged tree must pass", out)

    cases = [
        ("upward include", "muscle/FatigueModel.h", '\n#include "cli/Commands.h"\n',
         ["muscle/FatigueModel.h:", "layer 'muscle' includes \"cli/Commands.h\" of layer 'cli'"]),
        ("plugin includes natural coordinates", "plugin/MusclePath.h", '\n#include "natural_coords/Model.h"\n',
         ["plugin/MusclePath.h:", "of layer 'natural_coords'"]),
        ("natural formulation includes the plugin", "formulations/natural/NaturalBuilder.cpp",
         '\n#include "plugin/FatigueMuscleSubsystem.h"\n', ["formulations/natural/NaturalBuilder.cpp:", "of layer 'plugin'"]),
        ("natural_coords includes Simbody", "natural_coords/Model.cpp", "\n#include <Simbody.h>\n",
         ["natural_coords/Model.cpp:", "<Simbody.h> of Simbody"]),
        ("natural_coords names SimTK in code", "natural_coords/Model.cpp", "\nstatic int n = SimTK::Stage::Model;\n",
         ["natural_coords/Model.cpp: names Simbody"]),
        ("a sub-folder reaches up", "formulations/simbody/IdaReactions.cpp", '\n#include "validation/Report.h"\n',
         ["layer 'formulations/simbody' includes \"validation/Report.h\""]),
        ("a layer test reaches above its layer", "tests/muscle/ClosedForm.h", '\n#include "ida/StaticOptimizer.h"\n',
         ["layer 'tests/muscle' includes \"ida/StaticOptimizer.h\""]),
    ]
    for name, rel, text, needles in cases:
        root = pathlib.Path(tmp) / name.replace(" ", "_")
        shutil.copytree(base, root)
        append(root / rel, text)
        code, out = run(root)
        expect(code == 1, f"{name}: must fail", out)
        for n in needles:
            expect(n in out, f"{name}: the message must contain {n!r}", out)

    # Comments and strings that mention SimTK are not code.
    root = pathlib.Path(tmp) / "comment"
    shutil.copytree(base, root)
    append(root / "natural_coords/Model.cpp", '\n// cross-checks SimTK::Rotation\nstatic const char* s = "SimTK::x";\n')
    code, out = run(root)
    expect(code == 0, "a comment or string naming SimTK:: must pass", out)

    # The README's layout table must say what the table says.
    root = pathlib.Path(tmp) / "readme"
    shutil.copytree(base, root)
    readme = root / "README.md"
    readme.write_text(readme.read_text().replace("| muscle, wrap, Simbody, Eigen |", "| muscle, natural_coords, wrap, Simbody, Eigen |", 1))
    code, out = run(root)
    expect(code == 1 and "layout table says plugin/ depends on muscle, natural_coords" in out,
           "a README row that disagrees must fail", out)

for f in failures:
    print("FAILED:", f)
print(f"{checks - len(failures)} passed, {len(failures)} failed")
sys.exit(1 if failures else 0)
