"""Fields, rollouts, the controller and psfc.evaluate against psfc-eval."""
import csv
import json
import math

import numpy as np
import pytest

import psfc
from conftest import FIELD_FILES, psfc_eval_json, run_tool

KEYS = ["field", "targets", "reached_targets", "steps", "fitness", "time", "way", "coll", "wall", "reached"]


@pytest.mark.parametrize("table,weights", [("sfcr", None), ("sfcr", (1.0, 2.0, 0.5, 5.0))])
def test_evaluate_equals_psfc_eval_json_bit_for_bit(bin_dir, table, weights):
    extra = ["--weights", ",".join(map(repr, weights))] if weights else []
    expected = psfc_eval_json(bin_dir, table, FIELD_FILES, *extra)
    assert len(expected["fields"]) == 15
    kwargs = {"weights": weights} if weights else {}
    for fields in ([str(f) for f in FIELD_FILES], [psfc.load_field(f) for f in FIELD_FILES]):
        out = psfc.evaluate(table, fields, **kwargs)
        got = out.to_dict()
        for e, g in zip(expected["fields"], got["fields"], strict=True):
            # json.loads reads nlohmann's shortest round-trip digits back to the same doubles
            assert {k: e[k] for k in KEYS} == {k: g[k] for k in KEYS}
        assert out.total == expected["total"]
        assert got["weights"] == expected["weights"]
    # one thread or all: the same bits
    assert psfc.evaluate(psfc.sfcr(), FIELD_FILES[:4], threads=1).to_dict() == \
           psfc.evaluate(psfc.sfcr(), FIELD_FILES[:4], threads=2).to_dict()


def test_the_issue_example(bin_dir):
    target = np.array([1, -1, 0, 1, 0, -1, 1, 1, 0, 0, -1, 1], dtype=float)
    r = psfc.pso.minimize([-1] * 12, [1] * 12, [True] * 12,
                          lambda x: np.abs(x - target).sum(axis=1), seed=3, max_evaluations=20000)
    assert r.best_fitness == 0 and np.array_equal(r.best_position, target) and r.evaluations <= 20000
    out = psfc.evaluate(psfc.sfcr(), [psfc.load_field(FIELD_FILES[1])])
    expected = psfc_eval_json(bin_dir, "sfcr", [FIELD_FILES[1]])
    assert out.total == expected["total"]
    assert [(f.field, f.fitness, f.reached) for f in out.fields] == \
           [(f["field"], f["fitness"], f["reached"]) for f in expected["fields"]]


def test_field_objects_hold_the_file(tmp_path):
    path = FIELD_FILES[5]
    data = json.loads(path.read_text())
    f = psfc.load_field(path)
    assert f.name == data["name"] and f.file == str(path)
    assert f.size == tuple(data.get("size", [10.0, 10.0]))
    assert f.start == tuple(data["start"])
    assert np.array_equal(f.targets, np.array(data["targets"], dtype=float).reshape(-1, 2))
    walls = np.array(data.get("walls", []), dtype=float).reshape(-1, 4)
    assert np.array_equal(f.walls, walls)
    n_edges = sum(len(p) for p in data.get("obstacles", []))
    assert f.segments.shape == (4 + len(walls) + n_edges, 4)
    assert np.array_equal(f.segments[4:4 + len(walls)], walls)  # after the four outer walls
    assert f.to_json()["name"] == data["name"]


def test_generated_fields_are_deterministic(bin_dir):
    a = psfc.generate_fields("rooms", 3, 11, density=0.4)
    b = psfc.generate_fields("rooms", 1, 11, first=2, density=0.4)
    assert [f.name for f in a] == ["rooms-s11-0000", "rooms-s11-0001", "rooms-s11-0002"]
    assert b[0].name == a[2].name and np.array_equal(b[0].segments, a[2].segments)
    assert np.array_equal(b[0].targets, a[2].targets) and b[0].start == a[2].start
    c = psfc.generate_fields("rooms", 1, 12, first=2, density=0.4)
    assert not np.array_equal(c[0].segments, a[2].segments)
    assert psfc.evaluate("sfcr", a).total == sum(psfc.rollout(f, "sfcr", record=False).fitness for f in a)


def test_recorded_rollout_matches_its_outcome_and_psfc_eval_trace(bin_dir, tmp_path):
    for path in (FIELD_FILES[1], FIELD_FILES[6], FIELD_FILES[11]):
        field = psfc.load_field(path)
        r = psfc.rollout(field, "sfcr", record=True)
        plain = psfc.rollout(field, psfc.sfcr(), record=False)
        assert plain.trace is None and plain.fitness == r.fitness and plain.steps == r.steps
        assert r.fitness == psfc_eval_json(bin_dir, "sfcr", [path])["fields"][0]["fitness"]
        t = r.trajectory
        cols = psfc.Rollout.columns
        assert r.trace.shape == (r.steps, len(cols)) and list(t) == cols
        last = r.trace[-1]
        assert last[cols.index("target")] == len(r.targets) - 1 or not r.reached
        assert math.isclose(last[cols.index("t_s")], (r.steps - 1) * 0.1, rel_tol=1e-12)
        # episodes: a blocked step after a free one (the first step counts when blocked)
        coll = t["collision"]
        assert int(coll[0] + np.sum((coll[1:] == 1) & (coll[:-1] == 0))) == r.collisions
        # the last step starts within one step's travel (v <= 0.5 m/s, dt 0.1 s) of the end
        x, y, _ = r.final_pose
        assert math.hypot(x - last[cols.index("x_m")], y - last[cols.index("y_m")]) <= 0.05 + 1e-12
        if r.reached:  # the last target is reached after the last step: d_goal was near it
            assert last[cols.index("d_goal_m")] < 0.15 + 0.05
            assert math.hypot(x - field.targets[-1][0], y - field.targets[-1][1]) < 0.15
        steps = [t_["steps_used"] for t_ in r.targets]
        assert sum(steps) == r.steps
        assert all(np.sum(t["target"] == i) == n for i, n in enumerate(steps))
    # the same rows as psfc-eval --trace writes (17 significant digits: exact)
    run_tool(bin_dir, "psfc-eval", "sfcr", FIELD_FILES[6], "--trace", tmp_path)
    with open(tmp_path / (psfc.load_field(FIELD_FILES[6]).name + ".csv")) as fh:
        rows = list(csv.reader(fh))
    assert rows[0] == psfc.Rollout.columns
    csv_trace = np.array([[float(v) for v in row] for row in rows[1:]])
    assert np.array_equal(csv_trace, psfc.rollout(FIELD_FILES[6], "sfcr").trace)


def test_controller_gives_the_rollouts_commands():
    field = psfc.load_field(FIELD_FILES[2])
    r = psfc.rollout(field, "sfcr")
    cols = psfc.Rollout.columns
    sonar = [cols.index(f"sonar_{k}_m") for k in range(16)]
    c = psfc.Controller(psfc.sfcr())
    for row in r.trace[::37]:
        tx, ty = field.targets[int(row[cols.index("target")])]
        p = psfc.Percept(row[sonar], tx, ty, x=row[cols.index("x_m")], y=row[cols.index("y_m")],
                         heading=row[cols.index("theta_rad")])
        assert c.command(p) == (row[cols.index("v_mps")], row[cols.index("omega_radps")])
        step = c.step(p)
        assert step["bbc"] == row[cols.index("bbc")]
        assert step["inputs"]["d_front_m"] == row[cols.index("d_front_m")]
    # goal form: free space ahead, target straight ahead -> drive forward, no turn
    v, omega = c.command([5.0] * 16, 3.0, 0.0)
    assert v > 0 and omega == 0
    _, omega_left = c.command([5.0] * 16, 3.0, 1.0)
    assert omega_left > 0  # a target to the left turns left (CCW)
    with pytest.raises(ValueError, match="16 sonar ranges"):
        c.command([5.0] * 3, 1.0, 0.0)


def test_tables_load_and_save(tmp_path):
    t = psfc.sfcr()
    t.save(tmp_path / "t.json")
    back = psfc.load_table(str(tmp_path / "t.json"))
    assert back.text() == t.text()  # (== also compares where the bbcs came from: the file)
    assert all(np.array_equal(back.codes(b), t.codes(b)) for b in range(8))
    assert psfc.load_table("sfcr") == t
    assert t.codes(7).shape == (4, 5)
    assert psfc.rule_table_from_json(t.to_json()).text() == t.text()
    with pytest.raises(ValueError, match="bbc outside"):
        t.codes(8)


def test_the_gil_is_released_while_cpp_evaluates():
    import threading
    import time
    ticks, stop = [], threading.Event()

    def tick():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    worker = threading.Thread(target=tick)
    worker.start()
    time.sleep(0.01)
    start = time.perf_counter()
    psfc.evaluate("sfcr", FIELD_FILES * 4, threads=1)
    end = time.perf_counter()
    stop.set()
    worker.join()
    assert end - start > 0.05  # long enough to tell
    inside = [t for t in ticks if start + 0.01 < t < end - 0.01]
    assert len(inside) >= 5, (end - start, len(inside))


def test_python_threads_evaluate_at_once_with_the_same_results():
    from concurrent.futures import ThreadPoolExecutor
    fields = [psfc.load_field(f) for f in FIELD_FILES]
    alone = [psfc.evaluate("sfcr", [f]).total for f in fields]
    with ThreadPoolExecutor(4) as pool:
        together = list(pool.map(lambda f: psfc.evaluate("sfcr", [f], threads=1).total, fields))
    assert together == alone


def test_a_tuned_table_drives_its_behaviours_as_psfc_eval_does(bin_dir, tmp_path):
    """A table carrying "behaviour_parameters" (issue 16): the module reads them, and evaluates the
    table bit for bit as psfc-eval does; the parameter list names the numbers an experiment tunes."""
    params = psfc.behaviour_parameters()
    assert len(params) == 43 and params[0]["name"] == "goal.near_full_m"
    assert all(p["lower"] <= p["default"] <= p["upper"] for p in params)
    d = psfc.sfcr().to_json()
    d["behaviour_parameters"] = {"goal": {"near_full_m": 0.45, "v_near_ahead_mps": 0.3}, "obs": {"v_clear_turn_mps": 0.2}}
    path = tmp_path / "tuned.json"
    path.write_text(json.dumps(d))
    table = psfc.load_table(str(path))
    assert table.behaviour_parameters["goal"]["near_full_m"] == 0.45
    assert psfc.sfcr().behaviour_parameters is None
    expected = psfc_eval_json(bin_dir, str(path), FIELD_FILES)
    got = psfc.evaluate(table, [str(f) for f in FIELD_FILES]).to_dict()
    assert [f["fitness"] for f in got["fields"]] == [f["fitness"] for f in expected["fields"]]
    plain = psfc.evaluate(psfc.sfcr(), [str(f) for f in FIELD_FILES]).to_dict()
    assert [f["fitness"] for f in got["fields"]] != [f["fitness"] for f in plain["fields"]]
