"""Bad input raises ValueError with the C++ message: the file and the JSON path."""
import json

import pytest

import psfc
from conftest import FIELD_FILES


def write(tmp_path, name, text):
    path = tmp_path / name
    path.write_text(text)
    return path


def test_bad_field_files(tmp_path):
    good = json.loads(FIELD_FILES[0].read_text())
    missing = tmp_path / "nope.json"
    with pytest.raises(ValueError, match=f"{missing}: .*does not exist"):
        psfc.load_field(missing)
    broken = write(tmp_path, "broken.json", "{ not json")
    with pytest.raises(ValueError, match=str(broken)):
        psfc.load_field(broken)
    good["start"] = [1, 2, "east"]
    bad_start = write(tmp_path, "bad-start.json", json.dumps(good))
    with pytest.raises(ValueError) as e:
        psfc.load_field(str(bad_start))
    assert str(bad_start) in str(e.value) and "/start/2" in str(e.value)
    for call in (lambda: psfc.evaluate("sfcr", [bad_start]), lambda: psfc.rollout(bad_start, "sfcr")):
        with pytest.raises(ValueError, match="/start/2"):
            call()


def test_bad_tables_and_options(tmp_path):
    with pytest.raises(ValueError, match="no such rule-table file"):
        psfc.load_table(str(tmp_path / "missing.json"))
    t = psfc.sfcr().to_json()
    t["bbcs"][0]["codes"]["goal"] = [2, 0, 0, 0, 0]
    bad = write(tmp_path, "table.json", json.dumps(t))
    with pytest.raises(ValueError) as e:
        psfc.load_table(str(bad))
    assert str(bad) in str(e.value) and "/bbcs/0/codes/goal" in str(e.value)
    with pytest.raises(ValueError, match="/density"):
        psfc.generate_fields("office", 1, 1, density=2.0)
    with pytest.raises(ValueError, match='expected one of "office"'):
        psfc.generate_fields("castle", 1, 1)
    with pytest.raises(ValueError, match="weights"):
        psfc.evaluate("sfcr", FIELD_FILES[:1], weights=(1, 1, -1, 1))
    with pytest.raises(ValueError, match="no fields"):
        psfc.evaluate("sfcr", [])
    with pytest.raises(TypeError):
        psfc.evaluate(42, FIELD_FILES[:1])
