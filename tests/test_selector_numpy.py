"""The numpy reference of section V.7: winner take all, quiescence, divergence, batching."""

import warnings

import numpy as np
import pytest

from cortexmodel.errors import ConvergenceWarning, DivergenceError, ValidationError
from cortexmodel.selector import load_selector_params, select_approach_vector, select_batch
from cortexmodel.selector.equations import NEIGHBOUR_OFFSETS, neighbour_sum, smoothstep
from cortexmodel.selector.synthetic import bumps, reference_axes

R_MM, PHI_RAD = reference_axes()
SHAPE = (len(R_MM), len(PHI_RAD))


def run(I_T, I_F=None, **changes):
    params = load_selector_params()
    if changes:
        params = params.replace(**changes)
    I_F = np.round(0.8 * I_T) if I_F is None else I_F
    return select_approach_vector(I_T, I_F, R_MM, PHI_RAD, params=params)


def test_smoothstep_and_threshold_shape():
    h0, h1 = 0.2, 0.6
    x = np.array([0.0, h0, (h0 + h1) / 2, h1, 2.0])
    assert np.allclose(smoothstep(x, h0, h1), [0, 0, 0.5, 1, 1])


@pytest.mark.parametrize("kind", sorted(NEIGHBOUR_OFFSETS))
def test_neighbour_sum_matches_explicit_loops(kind):
    rng = np.random.default_rng(3)
    f = rng.uniform(size=(2, 5, 7))
    want = np.zeros_like(f)
    for b in range(2):
        for i in range(5):
            for j in range(7):
                for di, dj in NEIGHBOUR_OFFSETS[kind]:
                    if 0 <= i + di < 5 and 0 <= j + dj < 7:
                        want[b, i, j] += f[b, i + di, j + dj]
    assert np.allclose(neighbour_sum(f, kind), want)


def test_zero_input_stays_quiescent():
    res = run(np.zeros(SHAPE))
    assert res.converged
    assert res.active_cells_T == 0 and res.active_cells_F == 0
    assert res.winner is None and res.r_mm is None
    assert np.all(res.T < load_selector_params().h0)


def test_one_dominant_bump_wins():
    centre = (13.0, 7.0)
    res = run(bumps(SHAPE, [centre], [25.0], 2.5))
    assert res.single_peak
    assert np.hypot(res.winner[0] - centre[0], res.winner[1] - centre[1]) <= 1.0
    assert res.r_mm == R_MM[res.winner[0]] and res.phi_rad == PHI_RAD[res.winner[1]]


def test_two_bumps_give_exactly_one_winner_at_the_higher():
    high, low = (5.0, 5.0), (14.0, 15.0)
    res = run(bumps(SHAPE, [high, low], [24.0, 18.0], 2.0))
    assert res.single_peak
    assert res.winner == (5, 5)


def test_symmetric_input_selects_one_of_the_symmetric_cells():
    counts = bumps(SHAPE, [(6.0, 6.0), (13.0, 13.0)], [20.0, 20.0], 2.0)
    counts = 0.5 * (counts + counts[::-1, ::-1])
    assert np.array_equal(counts, counts[::-1, ::-1])
    for seed in (1, 2):
        params = load_selector_params().replace(seed=seed)
        res = select_approach_vector(counts, np.round(0.8 * counts), R_MM, PHI_RAD, params=params)
        assert res.single_peak
        assert res.winner in {(6, 6), (13, 13)}


def test_printed_model_keeps_both_bumps_in_distinct_rows_and_columns():
    # the row/column pools cannot inhibit a cell sharing neither row nor column with the winner
    counts = bumps(SHAPE, [(5.0, 5.0), (14.0, 15.0)], [24.0, 23.0], 2.0)
    res = run(counts, model="printed")
    assert res.converged
    p = load_selector_params()
    active = smoothstep(res.T, p.h0, p.h1)
    assert active[5, 5] > 0 and active[14, 15] > 0
    assert not res.single_peak


def test_batch_member_equals_single_run():
    I1 = bumps(SHAPE, [(5.0, 12.0)], [20.0], 2.0)
    I2 = bumps(SHAPE, [(12.0, 4.0)], [15.0], 3.0)
    p = load_selector_params()
    p2 = p.replace(name="other", h0=0.12)
    batch = select_batch([(I1, I1), (I2, 0.5 * I2)], R_MM, PHI_RAD, [p, p2], seeds=[5, 6])
    single = select_approach_vector(I2, 0.5 * I2, R_MM, PHI_RAD, params=p2, seed=6)
    assert batch[1].winner == single.winner
    assert batch[1].converged_tau == single.converged_tau
    assert np.array_equal(batch[1].T, single.T) and np.array_equal(batch[1].F, single.F)


def test_blow_up_gives_divergence_error_naming_the_parameter_set():
    counts = bumps(SHAPE, [(10.0, 10.0)], [20.0], 2.0)
    with pytest.raises(DivergenceError, match="huge-input"):
        run(counts, name="huge-input", weights={"T": {"WI": 1e8}})
    with pytest.raises(DivergenceError, match="big-step"):
        run(counts, name="big-step", dt_tau=3.0)  # Euler is unstable beyond dt = 2 tau


def test_not_converging_says_so_and_reports_peaks():
    counts = bumps(SHAPE, [(10.0, 10.0)], [20.0], 2.0)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        res = run(counts, convergence={"max_tau": 2.0})
    assert any(issubclass(w.category, ConvergenceWarning) for w in caught)
    assert not res.converged and res.converged_tau is None
    assert res.r_mm is None and res.winner is None
    assert res.simulated_tau == pytest.approx(2.0)


def test_bad_inputs_are_rejected():
    good = np.ones(SHAPE)
    with pytest.raises(ValidationError, match="finite"):
        run(np.full(SHAPE, np.nan))
    with pytest.raises(ValidationError, match="shape"):
        select_approach_vector(good, np.ones((3, 3)), R_MM, PHI_RAD)
    with pytest.raises(ValidationError, match="axes"):
        select_approach_vector(good, good, R_MM[:5], PHI_RAD)
    with pytest.raises(ValidationError, match="backend"):
        select_approach_vector(good, good, R_MM, PHI_RAD, backend="matlab")
