"""The package as installed by cmake --install, and the example script."""
import os
import pathlib
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR


def test_installed_package_imports_and_runs(tmp_path):
    build, cmake = os.environ.get("PSFC_BUILD_DIR"), os.environ.get("PSFC_CMAKE", "cmake")
    site = os.environ.get("PSFC_PYTHON_INSTALL_DIR")
    if not build or not site:
        pytest.skip("run through ctest (PSFC_BUILD_DIR, PSFC_PYTHON_INSTALL_DIR)")
    subprocess.run([cmake, "--install", build, "--component", "python", "--prefix", str(tmp_path)],
                   check=True, capture_output=True)
    code = ("import psfc, sys; print(psfc.__file__); "
            "print(psfc.evaluate('sfcr', [sys.argv[1]]).total)")
    env = dict(os.environ, PYTHONPATH=str(tmp_path / site))
    out = subprocess.run([sys.executable, "-c", code, str(SOURCE_DIR / "experiments/fields/field02.json")],
                         check=True, capture_output=True, text=True, env=env, cwd=tmp_path).stdout.split()
    assert pathlib.Path(out[0]).is_relative_to(tmp_path)
    import psfc
    assert float(out[1]) == psfc.evaluate("sfcr", [SOURCE_DIR / "experiments/fields/field02.json"]).total


def test_sweep_example_writes_a_png(tmp_path):
    png = tmp_path / "sweep.png"
    done = subprocess.run([sys.executable, str(SOURCE_DIR / "examples/sweep_c4.py"), str(png)],
                          capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert done.stdout.count("c4 =") == 4
