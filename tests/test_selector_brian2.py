"""The Brian2 network agrees with the numpy reference (1e-9 in every state variable)."""

import numpy as np
import pytest

from cortexmodel.selector import load_selector_params
from cortexmodel.selector.equations import build_problem, run_numpy
from cortexmodel.selector.network import run_brian2
from cortexmodel.selector.synthetic import bumps

SHAPE = (12, 10)
TOL = 1e-9
STATE = ("T", "F", "U", "V", "X", "Y", "G_T", "G_F")


def small_problem(batch=1, **changes):
    p = load_selector_params().replace(**changes) if changes else load_selector_params()
    inputs, params = [], []
    for b in range(batch):
        I_T = bumps(SHAPE, [(3 + b, 6 - b), (9, 2 + b)], [18.0 - b, 12.0 + 2 * b], 1.5)
        inputs.append((I_T, np.round(0.7 * I_T)))
        params.append(p.replace(name=f"m{b}", h0=p.h0 + 0.01 * b, h1=p.h1 - 0.02 * b))
    return build_problem(inputs, params, list(range(batch)))


def assert_same(a, b):
    assert a.steps == b.steps
    assert np.array_equal(a.converged_step, b.converged_step)
    for name in STATE:
        assert np.max(np.abs(getattr(a, name) - getattr(b, name))) <= TOL, name


def test_runtime_target_agrees_over_the_whole_run():
    problem = small_problem()
    steps = tuple(range(0, problem.max_steps))
    ref = run_numpy(problem, snapshot_steps=steps)
    got = run_brian2(problem, target="numpy", snapshot_steps=steps)
    assert ref.converged_step[0] > 0
    assert_same(ref, got)
    assert set(ref.snapshots) == set(got.snapshots) and len(got.snapshots) == ref.steps
    for s, (T, F) in ref.snapshots.items():  # every step of the run
        assert np.max(np.abs(T - got.snapshots[s][0])) <= TOL
        assert np.max(np.abs(F - got.snapshots[s][1])) <= TOL


def test_runtime_target_agrees_batched_with_different_parameters():
    problem = small_problem(batch=3, neighbourhood="eight")
    assert_same(run_numpy(problem), run_brian2(problem, target="numpy"))


@pytest.mark.slow
def test_cpp_standalone_agrees_single_and_batched():
    for batch in (1, 3):
        problem = small_problem(batch=batch)
        assert_same(run_numpy(problem), run_brian2(problem, target="cpp_standalone"))
