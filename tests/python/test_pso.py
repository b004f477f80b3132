"""psfc.pso.minimize: libpso on a Python batch fitness."""
import os
import signal

import numpy as np
import pytest

import psfc


def test_sphere_continuous_reaches_the_minimum():
    shift = np.array([1.5, -2.0, 0.25, 3.0, -0.5])
    calls = []

    def sphere(x):
        calls.append(x.shape)
        return ((x - shift) ** 2).sum(axis=1)

    r = psfc.pso.minimize([-5] * 5, [5] * 5, [False] * 5, sphere, seed=1, max_evaluations=20000)
    assert r.best_fitness < 1e-8
    np.testing.assert_allclose(r.best_position, shift, atol=1e-4)
    assert r.evaluations == 20000 and r.stop_reason == "max_evaluations"
    # once per iteration, the whole batch: one call per record, every row a candidate
    assert len(calls) == len(r.records) == r.iterations
    assert all(rows <= 40 and dims == 5 for rows, dims in calls)
    assert sum(rows for rows, _ in calls) == r.evaluations
    # the records: cumulative evaluations, a non-increasing best that ends at the result
    evals = [rec["evaluations"] for rec in r.records]
    best = [rec["best"] for rec in r.records]
    assert evals == sorted(evals) and evals[-1] == r.evaluations
    assert all(b >= c for b, c in zip(best, best[1:])) and best[-1] == r.best_fitness
    # the reported best is what the fitness says of the reported position
    assert sphere(r.best_position[None, :])[0] == r.best_fitness


def test_hidden_ternary_target_is_found():
    rng = np.random.default_rng(2024)
    target = rng.integers(-1, 2, size=15).astype(float)
    seen = []

    def distance(x):
        assert x.dtype == np.float64 and x.ndim == 2
        assert np.all(np.isin(x, (-1.0, 0.0, 1.0)))  # integer columns arrive decoded
        seen.append(len(x))
        return np.abs(x - target).sum(axis=1)

    r = psfc.pso.minimize([-1] * 15, [1] * 15, [True] * 15, distance, seed=5, max_iterations=300,
                          velocity="inertia", inertia="sigmoid", topology="global_best",
                          mutation_probability=0.05, local_search_stall=3, target_fitness=0)
    assert r.best_fitness == 0
    assert np.array_equal(r.best_position, target)
    assert r.stop_reason == "target_fitness"
    assert sum(seen) == r.evaluations  # the cache answers repeats: each point evaluated once


def test_the_same_seed_gives_the_same_run_and_another_seed_another():
    def f(x):
        return np.abs(x - 0.3).sum(axis=1) + np.cos(5 * x).sum(axis=1)

    args = ([-2] * 6, [2] * 6, [False] * 6, f)
    a = psfc.pso.minimize(*args, seed=9, max_iterations=40)
    b = psfc.pso.minimize(*args, seed=9, max_iterations=40)
    c = psfc.pso.minimize(*args, seed=10, max_iterations=40)
    assert a.best_fitness == b.best_fitness and np.array_equal(a.best_position, b.best_position)
    assert [(r["best"], r["mean"], r["diversity"]) for r in a.records] == \
           [(r["best"], r["mean"], r["diversity"]) for r in b.records]
    assert not np.array_equal(a.best_position, c.best_position)


@pytest.mark.parametrize("options", [
    dict(seed=3, max_evaluations=5000),
    dict(seed=4, max_iterations=60, velocity="spso2011", topology="adaptive_random"),
])
def test_python_fitness_gives_the_cpp_fitness_result(options):
    """Same problem, same seed: a numpy fitness and the same function in C++ (libpso without
    Python in the loop) give bit-identical runs (the fitness values are exact here)."""
    n = 10
    lower, upper = [-50] * n, [50] * n
    py = psfc.pso.minimize(lower, upper, [False] * n, lambda x: x[:, 0].copy(), **options)
    cpp = psfc.pso._minimize_builtin(lower, upper, [False] * n, "first", **options)
    assert py.best_fitness == cpp.best_fitness and np.array_equal(py.best_position, cpp.best_position)
    assert py.evaluations == cpp.evaluations and py.records[-1]["mean"] == cpp.records[-1]["mean"]

    target = [float((3 * d) % 7 - 3) for d in range(n)]  # integers: |x - t| sums exactly
    py = psfc.pso.minimize([-3] * n, [3] * n, [True] * n, lambda x: np.abs(x - target).sum(axis=1), **options)
    cpp = psfc.pso._minimize_builtin([-3] * n, [3] * n, [True] * n, "abs", target, **options)
    assert py.best_fitness == cpp.best_fitness and np.array_equal(py.best_position, cpp.best_position)
    assert [r["best"] for r in py.records] == [r["best"] for r in cpp.records]


def test_options_are_libpsos_names_and_checks():
    names = psfc.pso.option_names()
    assert "swarm_size" in names and "max_evaluations" in names
    defaults = psfc.pso.default_options()
    assert set(defaults) == set(names)
    with pytest.raises(ValueError, match=r"/swarm_size: expected an integer in \[1, "):
        psfc.pso.minimize([0], [1], [False], lambda x: x[:, 0], swarm_size=0, max_iterations=2)
    with pytest.raises(ValueError, match=r'/velocity: expected one of'):
        psfc.pso.minimize([0], [1], [False], lambda x: x[:, 0], velocity="fast", max_iterations=2)
    with pytest.raises(ValueError, match=r'unknown key "swarmsize"'):
        psfc.pso.minimize([0], [1], [False], lambda x: x[:, 0], swarmsize=5, max_iterations=2)
    with pytest.raises(ValueError, match="no stopping criterion"):
        psfc.pso.minimize([0], [1], [False], lambda x: x[:, 0])
    with pytest.raises(ValueError, match="differ in length"):
        psfc.pso.minimize([0, 0], [1], [False], lambda x: x[:, 0], max_iterations=2)
    with pytest.raises(ValueError, match="lower"):  # libpso's own check of the box
        psfc.pso.minimize([2], [1], [False], lambda x: x[:, 0], max_iterations=2)
    # an infinite target is allowed as in the JSON files ("-inf"), a finite one stops the run
    r = psfc.pso.minimize([0], [1], [False], lambda x: x[:, 0], max_iterations=5, target_fitness=float("-inf"))
    assert r.iterations == 5


def test_fitness_errors_reach_python():
    with pytest.raises(ValueError, match="one value per row"):
        psfc.pso.minimize([0] * 3, [1] * 3, [False] * 3, lambda x: x[:1, 0], max_iterations=3)
    with pytest.raises(TypeError, match="must return numbers"):
        psfc.pso.minimize([0] * 3, [1] * 3, [False] * 3, lambda x: ["a"] * len(x), max_iterations=3)
    with pytest.raises(ZeroDivisionError):
        psfc.pso.minimize([0] * 3, [1] * 3, [False] * 3, lambda x: 1 / 0, max_iterations=3)
    # the module is still usable afterwards
    assert psfc.pso.minimize([0], [1], [False], lambda x: x[:, 0], max_iterations=3).iterations == 3


def test_ctrl_c_interrupts_a_run():
    calls = []

    def fitness(x):
        calls.append(1)
        if len(calls) == 3:
            os.kill(os.getpid(), signal.SIGINT)
        return x.sum(axis=1)

    with pytest.raises(KeyboardInterrupt):
        psfc.pso.minimize([0] * 4, [1] * 4, [False] * 4, fitness, max_iterations=1000)
    assert len(calls) <= 4
