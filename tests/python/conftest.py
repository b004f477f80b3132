"""Shared fixtures: where the build's tools and the repository's experiments are.

ctest sets PYTHONPATH (the module of the build), PSFC_BIN_DIR (its bin/ tools) and
PSFC_SOURCE_DIR; run by hand: PYTHONPATH=build/python PSFC_BIN_DIR=build/bin python3 -m pytest tests/python
"""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("PSFC_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
FIELDS_DIR = SOURCE_DIR / "experiments" / "fields"
FIELD_FILES = [FIELDS_DIR / f"field{i:02d}.json" for i in range(1, 16)]


@pytest.fixture(scope="session")
def bin_dir():
    path = pathlib.Path(os.environ.get("PSFC_BIN_DIR", SOURCE_DIR / "build" / "bin"))
    if not (path / "psfc-eval").exists():
        pytest.fail(f"no psfc-eval in {path}: set PSFC_BIN_DIR to the build's bin/")
    return path


def run_tool(bin_dir, tool, *args, cwd=None):
    """Runs a tool of the build; returns its stdout (fails the test on a non-zero status)."""
    done = subprocess.run([str(bin_dir / tool), *map(str, args)], capture_output=True, text=True, cwd=cwd)
    assert done.returncode == 0, f"{tool} {args}: status {done.returncode}\n{done.stderr}"
    return done.stdout


def psfc_eval_json(bin_dir, table, fields, *extra):
    return json.loads(run_tool(bin_dir, "psfc-eval", table, *fields, "--json", *extra))
