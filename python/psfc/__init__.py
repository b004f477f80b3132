"""PSFC toolkit from Python: particle swarm optimisation (psfc.pso), fuzzy behaviour
coordination (rule tables, the CDB controller) and the robot simulator (fields, rollouts,
evaluations, staged experiments). A thin layer over the C++ libraries (the compiled _psfc).

    import numpy as np, psfc
    r = psfc.pso.minimize([-5] * 3, [5] * 3, [False] * 3, lambda x: (x ** 2).sum(axis=1),
                          seed=1, max_evaluations=4000)
    out = psfc.evaluate(psfc.sfcr(), [psfc.load_field("experiments/fields/field02.json")])
"""
import sys as _sys

from . import _psfc
from ._psfc import (Controller, Evaluation, ExperimentResult, Field, FieldScore, Percept,
                    Rollout, RuleTable, behaviour_parameters, evaluate, field_families, generate_fields, load_field,
                    load_table, pso, rollout, rule_table_from_json, run_experiment, sfcr)

# `import psfc.pso` as well as `psfc.pso`: the submodule lives in the extension.
_sys.modules[__name__ + ".pso"] = pso

__all__ = ["Controller", "Evaluation", "ExperimentResult", "Field", "FieldScore", "Percept",
           "Rollout", "RuleTable", "behaviour_parameters", "evaluate", "field_families", "generate_fields", "load_field",
           "load_table", "pso", "rollout", "rule_table_from_json", "run_experiment", "sfcr"]
