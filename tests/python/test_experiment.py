"""psfc.run_experiment against psfc-optimize, and Ctrl-C."""
import json
import os
import signal

import pytest

import psfc
from conftest import FIELDS_DIR, run_tool


def tiny_experiment(tmp_path, bbc=3, fields=("field04.json", "field09.json"), iterations=4):
    e = {
        "format": "psfc-experiment", "version": 1, "name": "tiny",
        "bbc": bbc, "fields": [str(FIELDS_DIR / f) for f in fields],
        "weights": {"c1": 1, "c2": 1, "c3": 1, "c4": 5},
        "swarm": {"swarm_size": 6, "max_iterations": iterations, "topology": "ring",
                  "mutation_probability": 0.05, "mutation_centre": "personal_best", "local_search_stall": 2},
        "seed": 4, "threads": 1,
        "output": {"table": str(tmp_path / "out" / "table.json"), "log": str(tmp_path / "out" / "log.csv")},
    }
    path = tmp_path / "tiny.json"
    path.write_text(json.dumps(e))
    return path


def test_same_seed_same_result_as_psfc_optimize(bin_dir, tmp_path):
    path = tiny_experiment(tmp_path)
    reports = []
    r = psfc.run_experiment(path, seed=7, progress=reports.append)
    run_tool(bin_dir, "psfc-optimize", path, "--seed", 7, "--quiet")
    table = json.loads((tmp_path / "out" / "table.json").read_text())
    ours = r.table.to_json()
    assert r.done
    assert ours["bbcs"] == table["bbcs"]
    prov = ours["provenance"]
    assert prov["tool"] == "psfc.run_experiment" and table["provenance"]["tool"] == "psfc-optimize"
    # everything else of the provenance is the same: stages, fitness, terms, seed, counts, hash
    assert {k: v for k, v in prov.items() if k != "tool"} == \
           {k: v for k, v in table["provenance"].items() if k != "tool"}
    assert r.stages == table["provenance"]["stages"] and r.evaluations == prov["evaluations"]
    assert r.log == (tmp_path / "out" / "log.csv").read_text()
    assert r.hash == table["provenance"]["experiment_hash"]
    # one progress report per iteration, the log's rows
    assert len(reports) == 4 and len(r.log.splitlines()) == 1 + 4
    assert [p["iteration"] for p in reports] == [1, 2, 3, 4] and reports[-1]["stage_finished"]
    assert reports[-1]["best"] == r.stages[0]["objective"]
    # a report holds a swarm record's keys (those of psfc.pso.minimize's records) and the stage's
    record_keys = {"iteration", "evaluations", "cache_hits", "best", "mean", "diversity", "inertia", "elapsed_s"}
    assert all(record_keys | {"stage", "stage_count", "bbcs", "stage_finished"} <= set(p) for p in reports)
    assert all(a["elapsed_s"] <= b["elapsed_s"] for a, b in zip(reports, reports[1:]))
    # another seed, another search (the log differs)
    assert psfc.run_experiment(path, seed=8).log != r.log


def test_progress_can_stop_and_ctrl_c_interrupts(tmp_path):
    path = tiny_experiment(tmp_path, iterations=50)
    r = psfc.run_experiment(path, progress=lambda p: p["iteration"] < 2)
    assert not r.done and len(r.log.splitlines()) == 1 + 2 and r.stages == []

    seen = []

    def interrupt(p):
        seen.append(p["iteration"])
        if p["iteration"] == 2:
            os.kill(os.getpid(), signal.SIGINT)

    with pytest.raises(KeyboardInterrupt):
        psfc.run_experiment(path, progress=interrupt)
    assert seen == [1, 2]
    # still usable afterwards
    assert psfc.run_experiment(path, progress=lambda p: p["iteration"] < 1).log.count("\n") == 2


def test_bad_experiments_raise_value_error_naming_the_file(tmp_path):
    path = tiny_experiment(tmp_path)
    data = json.loads(path.read_text())
    data["swarm"]["swarm_size"] = 0
    bad = tmp_path / "bad-swarm.json"
    bad.write_text(json.dumps(data))
    with pytest.raises(ValueError) as e:
        psfc.run_experiment(bad)
    assert str(bad) in str(e.value) and "/swarm/swarm_size" in str(e.value)
    with pytest.raises(ValueError, match="threads"):
        psfc.run_experiment(path, threads=0)
    with pytest.raises(TypeError):
        psfc.run_experiment(path, progress=3)
