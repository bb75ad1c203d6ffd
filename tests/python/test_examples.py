"""The examples run as the README gives them (with their output in a temporary folder)."""

import os
import subprocess
import sys

import pytest

EXAMPLES = os.path.join(os.environ.get("SENSEPATH_SOURCE", "."), "python", "examples")


def run(script, folder, *args):
    done = subprocess.run([sys.executable, os.path.join(EXAMPLES, script), *args], cwd=folder,
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return done.stdout


def is_png(path):
    with open(path, "rb") as f:
        return f.read(8) == b"\x89PNG\r\n\x1a\n"


def test_surface_study(tmp_path):
    out = run("surface_study.py", tmp_path, "--count", "4", "--points", "40")
    assert is_png(tmp_path / "surface.png")
    assert out.startswith("4 seeded pairs, 40 x 40 grid points each")


def test_optimizer_comparison(tmp_path):
    # The quick optimizers only, to keep the test short.
    args = ["--count", "3", "--planners", "dubins-bracket,dubins-parabola,dubins-nlopt", "--jobs", "2"]
    out = run("optimizer_comparison.py", tmp_path, *args)
    assert is_png(tmp_path / "optimizers.png") and (tmp_path / "optimizers.sqlite").exists()
    assert out.startswith("9 runs done, 0 already in optimizers.sqlite")
    assert "dubins-parabola" in out
