"""Synthetic solution maps for tests, tuning and benchmarks (not from the dissertation).

Maps are integer-valued "counts" on the reference grid, built from Gaussian bumps, so that the
right answer is known: the selector should pick the cell of the highest bump.
"""

from __future__ import annotations

import numpy as np

from cortexmodel.paths import load_reference


def reference_axes(n_r: int | None = None, n_phi: int | None = None):
    """Cell centres of a wrist-placement grid: r in (0, 200] mm, phi in (0, 2] rad.

    The grid size defaults to the reference file's ``approach_vector_selector.grid``.
    """
    grid = load_reference()["approach_vector_selector"]["grid"]
    n_r = int(grid["rows"]) if n_r is None else n_r
    n_phi = int(grid["cols"]) if n_phi is None else n_phi
    r_mm = (np.arange(n_r) + 0.5) * (200.0 / n_r)
    phi_rad = (np.arange(n_phi) + 0.5) * (2.0 / n_phi)
    return r_mm, phi_rad


def bumps(shape: tuple[int, int], centres, heights, width_cells: float = 2.0,
          round_counts: bool = True) -> np.ndarray:
    """Sum of isotropic Gaussian bumps (centres in cell units), as non-negative counts."""
    i, j = np.mgrid[0:shape[0], 0:shape[1]]
    out = np.zeros(shape)
    for (ci, cj), h in zip(centres, heights, strict=True):
        out += h * np.exp(-((i - ci) ** 2 + (j - cj) ** 2) / (2.0 * width_cells**2))
    out[out < 0.5] = 0.0
    return np.round(out) if round_counts else out


def battery(shape: tuple[int, int], seed: int = 0) -> list[dict]:
    """The tuning battery: single bumps, two unequal bumps, two equal (mirror) bumps.

    Each item has ``I_T``, ``I_F`` (I_F = 0.8 I_T rounded, a weaker VF2 map), ``kind`` and
    ``targets``: the cells any of which counts as a correct choice.
    """
    rng = np.random.default_rng(seed)
    n_r, n_phi = shape
    items = []
    for _ in range(4):
        c = (rng.uniform(4, n_r - 5), rng.uniform(4, n_phi - 5))
        counts = bumps(shape, [c], [rng.uniform(8, 30)], rng.uniform(1.5, 3.0))
        items.append({"kind": "one bump", "I": counts, "targets": [c]})
    for _ in range(4):
        c1 = (rng.uniform(3, n_r / 2 - 2), rng.uniform(3, n_phi / 2 - 2))
        c2 = (rng.uniform(n_r / 2 + 2, n_r - 4), rng.uniform(n_phi / 2 + 2, n_phi - 4))
        h = rng.uniform(10, 30)
        counts = bumps(shape, [c1, c2], [h, 0.75 * h], 2.0)
        items.append({"kind": "two bumps", "I": counts, "targets": [c1]})
    for k in range(2):
        c1 = (n_r / 2 - 4.5 + k, n_phi / 2 - 4.5)
        c2 = (n_r - 1 - c1[0], n_phi - 1 - c1[1])
        counts = bumps(shape, [c1, c2], [20.0, 20.0], 2.0)
        counts = 0.5 * (counts + counts[::-1, ::-1])  # exactly point-symmetric
        items.append({"kind": "symmetric", "I": counts, "targets": [c1, c2]})
    for item in items:
        item["I_T"] = item.pop("I")
        item["I_F"] = np.round(0.8 * item["I_T"])
    return items
