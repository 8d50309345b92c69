"""Choose h0, h1, the input scaling and dt of the Approach Vector Selector, reproducibly.

The dissertation gives table 14's weights but not the thresholds h0/h1 of f and g, the time
step, or how the solution counts were scaled (section V.8). This script chooses them with a
fixed procedure, not by looking at where the answer lands:

1. A battery of inputs with a known right answer (``cortexmodel.selector.synthetic.battery``:
   single bumps, two unequal bumps at different r and phi, two equal mirror-image bumps), plus
   the real solution maps of the default hand if ``cortexmodel.hand`` is installed (right
   answer there: any cell where both maps are non-zero).
2. Stage 1, at dt = 0.1 tau: for both models (``printed`` and ``global_pool``) and every
   (h0, h1 - h0, input peak) on a small grid, run the whole battery (numpy, one batch) and
   count successes: converged, exactly one active cell in T and in F, at the same cell,
   within 1.5 cells of a target bump centre (or inside the real maps' support).
3. The setting chosen is the one of the ``global_pool`` model with the most successes, then the
   most successful neighbours on the grid (robustness), then the fastest mean convergence.
4. Stage 2: for that setting, the largest dt in DT_CANDIDATES at which every input still
   succeeds, the winners of the non-symmetric inputs equal those at dt = 0.02 and their
   convergence times are within 10 % (for the mirror-symmetric inputs the time to break the
   symmetry, and which of the two cells wins, depends on the rounding, so only success counts).

Run ``python tools/tune_selector.py`` (about a minute); it writes
``tools/tune_selector_table.md``. Copy the chosen values into ``configs/selector/default.yaml``.
"""

from __future__ import annotations

import argparse
import itertools
import sys
import time
import warnings
from pathlib import Path

import numpy as np

from cortexmodel.io import write_text_atomic
from cortexmodel.selector import load_selector_params, select_batch
from cortexmodel.selector.synthetic import battery, reference_axes

H0 = (0.05, 0.1, 0.15, 0.2, 0.3)
WIDTH = (0.1, 0.2, 0.3, 0.5)
PEAK = (3.0, 4.0, 5.0, 7.5, 10.0, 15.0)
DT_CANDIDATES = (0.5, 0.25, 0.2, 0.1, 0.05)
DT_REFERENCE = 0.02
TABLE = Path(__file__).with_name("tune_selector_table.md")


def real_maps():
    """The default hand's solution maps, or None if the hand package is not installed."""
    try:
        from cortexmodel.hand import DEFAULT_HAND_PATH, load_hand
        from cortexmodel.hand.solution_maps import compute_solution_maps
    except ImportError:
        return None
    return compute_solution_maps(load_hand(DEFAULT_HAND_PATH), object_mm=40.0, epsilon_rad=None)


def success(result, item) -> bool:
    if not result.single_peak:
        return False
    i, j = result.winner
    if item["kind"] == "real":
        return bool(item["I_T"][i, j] > 0 and item["I_F"][i, j] > 0)
    return any(np.hypot(i - ci, j - cj) <= 1.5 for ci, cj in item["targets"])


def run_grid(items, r_mm, phi_rad, base, model, seeds):
    settings = list(itertools.product(H0, WIDTH, PEAK))
    inputs, params, member_seeds, owner = [], [], [], []
    for k, (h0, width, peak) in enumerate(settings):
        p = base.replace(name=f"{model} h0={h0} h1={h0 + width:g} peak={peak:g}", model=model,
                         h0=h0, h1=h0 + width, input={"peak": peak})
        for n, item in enumerate(items):
            inputs.append((item["I_T"], item["I_F"]))
            params.append(p)
            member_seeds.append(seeds + n)
            owner.append((k, n))
    results = select_batch(inputs, r_mm, phi_rad, params, backend="numpy", seeds=member_seeds)
    score = np.zeros(len(settings), int)
    conv = np.zeros(len(settings))
    for (k, n), res in zip(owner, results, strict=True):
        ok = success(res, items[n])
        score[k] += ok
        conv[k] += (res.converged_tau or base.convergence.max_tau) / len(items)
    return settings, score, conv


def neighbours_ok(settings, score, k, best):
    idx = {s: n for n, s in enumerate(settings)}
    count = 0
    for axis, values in ((0, H0), (1, WIDTH), (2, PEAK)):
        pos = values.index(settings[k][axis])
        for d in (-1, 1):
            if 0 <= pos + d < len(values):
                s = list(settings[k])
                s[axis] = values[pos + d]
                count += score[idx[tuple(s)]] == best
    return count


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=str(TABLE))
    parser.add_argument("--no-real-maps", action="store_true")
    args = parser.parse_args(argv)
    warnings.simplefilter("ignore")  # non-converged settings are counted, not reported
    t0 = time.time()
    base = load_selector_params().replace(dt_tau=0.1)
    r_mm, phi_rad = reference_axes()
    items = battery((len(r_mm), len(phi_rad)), seed=0)
    maps = None if args.no_real_maps else real_maps()
    if maps is not None:
        r_mm, phi_rad = maps.r_mm, maps.phi_rad
        items.append({"kind": "real", "I_T": maps.I_T, "I_F": maps.I_F, "targets": []})
    lines = ["# Approach Vector Selector: choice of h0, h1, input peak and dt",
             "", f"Generated by `python tools/tune_selector.py` ({len(items)} inputs: "
             + ", ".join(sorted({it['kind'] for it in items})) + ").", ""]
    chosen = {}
    for model in ("printed", "global_pool"):
        settings, score, conv = run_grid(items, r_mm, phi_rad, base, model, seeds=100)
        best = score.max()
        ranked = sorted(range(len(settings)), key=lambda k: (
            -score[k], -neighbours_ok(settings, score, k, best), conv[k]))
        chosen[model] = (settings[ranked[0]], score[ranked[0]])
        lines += [f"## Stage 1, model `{model}` (dt = 0.1 tau)", "",
                  f"Best: {best}/{len(items)} inputs selected correctly; "
                  f"{int((score == best).sum())} of {len(settings)} settings reach it.", "",
                  "| h0 | h1 | input peak | successes | successful grid neighbours "
                  "| mean convergence (tau) |", "|---|---|---|---|---|---|"]
        for k in ranked[:12]:
            h0, w, p = settings[k]
            lines.append(f"| {h0:g} | {h0 + w:g} | {p:g} | {score[k]}/{len(items)} | "
                         f"{neighbours_ok(settings, score, k, best)} | {conv[k]:.1f} |")
        lines.append("")
        print(f"{model}: best {best}/{len(items)}", file=sys.stderr)
    (h0, w, peak), _ = chosen["global_pool"]
    tuned = base.replace(h0=h0, h1=h0 + w, input={"peak": peak})

    def run_dt(dt):
        p = tuned.replace(dt_tau=dt)
        return select_batch([(it["I_T"], it["I_F"]) for it in items], r_mm, phi_rad, p,
                            backend="numpy", seeds=[100 + n for n in range(len(items))])

    ref = run_dt(DT_REFERENCE)
    lines += ["## Stage 2: time step", "", f"Reference dt = {DT_REFERENCE} tau.", "",
              "| dt (tau) | all succeed, same winners | max convergence-time error | accepted |",
              "|---|---|---|---|"]
    chosen_dt = DT_REFERENCE
    for dt in DT_CANDIDATES:
        res = run_dt(dt)
        plain = [n for n, it in enumerate(items) if it["kind"] != "symmetric"]
        same = all(res[n].winner == ref[n].winner for n in plain) and all(
            success(a, it) for a, it in zip(res, items, strict=True))
        errs = [abs((res[n].converged_tau or np.inf) - ref[n].converged_tau)
                / ref[n].converged_tau for n in plain if ref[n].converged_tau]
        err = max(errs) if errs else np.inf
        ok = same and err <= 0.10
        lines.append(f"| {dt:g} | {same} | {100 * err:.1f} % | {ok} |")
        if ok and chosen_dt == DT_REFERENCE:
            chosen_dt = dt
    lines += ["", "## Result", "",
              f"* printed model: best {chosen['printed'][1]}/{len(items)} "
              f"(at h0 = {chosen['printed'][0][0]:g}, h1 = "
              f"{chosen['printed'][0][0] + chosen['printed'][0][1]:g}, "
              f"peak = {chosen['printed'][0][2]:g})",
              f"* global_pool model: h0 = {h0:g}, h1 = {h0 + w:g}, input peak = {peak:g}, "
              f"dt = {chosen_dt:g} tau ({chosen['global_pool'][1]}/{len(items)})",
              "", f"Run time {time.time() - t0:.0f} s.", ""]
    write_text_atomic(args.out, "\n".join(lines))
    print("\n".join(lines[-5:]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
