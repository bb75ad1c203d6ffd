"""Fixtures of the Python module's tests. ctest runs them with PYTHONPATH at the built module
(build/python), SENSEPATH_BIN at the command line they are compared with, and pytest's
temporary folders under the build tree (--basetemp)."""

import json
import os
import subprocess

import pytest

import sensepath

THESIS_SCENARIO = {
    "vehicle": {"x": 300.0, "y": 500.0, "heading": 0.35},
    "targets": [[2600.0, 1900.0], [3400.0, 800.0], [1700.0, 3300.0]],
}


@pytest.fixture
def scenario():
    return sensepath.Scenario(THESIS_SCENARIO)


class Cli:
    """Runs the sensepath executable, as a reader of the README would."""

    def __init__(self, binary, folder):
        self.binary = binary
        self.folder = folder

    def run(self, *args):
        return subprocess.run([self.binary, *map(str, args)], cwd=self.folder, capture_output=True,
                              text=True, timeout=120)

    def json(self, *args):
        done = self.run(*args)
        assert done.returncode in (0, 1), done.stderr
        return json.loads(done.stdout)

    def error(self, *args):
        """The one line a bad input gives, without the 'sensepath: error: ' prefix."""
        done = self.run(*args)
        assert done.returncode == 2, (done.stdout, done.stderr)
        lines = done.stderr.splitlines()
        assert len(lines) == 1, done.stderr
        prefix = "sensepath: error: "
        assert lines[0].startswith(prefix)
        return lines[0][len(prefix):]


@pytest.fixture
def cli(tmp_path):
    binary = os.environ.get("SENSEPATH_BIN")
    if not binary:
        pytest.fail("SENSEPATH_BIN is not set (ctest sets it to build/bin/sensepath)")
    return Cli(binary, tmp_path)
