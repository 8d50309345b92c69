"""Lesion studies: intact and lesioned circuits on the same seeds, the deficit metrics, and
the ablation findings of chapter VI (the reference file's ``lesion_literature``) checked.

A lesion study is a sweep (:mod:`cortexmodel.experiments.sweep`) whose run function is
:func:`run_lesion_trial`: lesion the shipped circuit (:func:`cortexmodel.circuit.lesion`, a
pure function), run one trial (:func:`cortexmodel.sim.run_trial`) and measure it
(:func:`trial_metrics`). Per lesion set the runs are aggregated (:func:`aggregate`) and each
finding is decided by a stated metric and threshold (:data:`FINDINGS`), so a reader can see
why a finding is marked reproduced or not.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass
from functools import lru_cache
from typing import Any

import numpy as np

from cortexmodel.experiments.sweep import RunSpec

METRIC_DOCS = {
    "success": "the dowel was grasped and lifted (fraction of trials)",
    "pad_opposition": "grasped in pad opposition (fraction)",
    "palm_opposition": "grasped in palm opposition, a whole-hand grasp (fraction)",
    "peak_aperture_mm": "peak thumb-index aperture (mm, mean)",
    "peak_aperture_sd_mm": "peak aperture standard deviation within a dowel length (mm, mean)",
    "aperture_scaling": "peak aperture increase per mm of dowel length, 40 to 80 mm (mm/mm)",
    "premature_enclose": "Enclose started before 80 % of the transport was done (fraction)",
    "enclose_transport_fraction": "fraction of the transport done at enclose onset (mean)",
    "enclose_lead_s": "end of transport minus enclose onset (s, mean; > 0: before the end)",
    "contacts_before_preshape": "contacts before the preshape was complete (mean count)",
    "orientation_error_rad": "grasping-plane to object-plane angle at first contact (rad, mean)",
    "grasp_command": "area 7 issued the grasp command (fraction)",
    "reach_released": "the reach was released (fraction)",
    "reach_latency_s": "grasp command to reach onset (s, mean)",
    "contact": "the hand made contact with the dowel (fraction)",
    "released": "the hand let go of the object at the end (fraction of trials with contact)",
    "withdrew": "the hand withdrew from the object on contact (fraction of trials with contact)",
}


#: Enclose is premature when it starts before this fraction of the transport (reach onset to
#: the end of Move_fast) is done: Enclose belongs to the final, slow approach (section V.5),
#: and the intact circuit releases it at about 0.9 of the transport.
PREMATURE_FRACTION = 0.8


def trial_metrics(result) -> dict[str, Any]:
    """The per-trial deficit metrics of one :class:`~cortexmodel.sim.TrialResult` (flat)."""
    out, ev, sm = result.outcome, result.events, result.summary
    enclose, transport_end = ev.get("enclose_onset"), sm.get("transport_end_s")
    onset = ev.get("reach_onset")
    lead = None if enclose is None or transport_end is None else transport_end - enclose
    fraction = None
    if None not in (enclose, transport_end, onset) and transport_end > onset:
        fraction = (enclose - onset) / (transport_end - onset)
    opposition = out.get("opposition")
    return {
        "success": bool(out.get("success")),
        "opposition": opposition or "none",
        "pad_opposition": opposition == "pad",
        "palm_opposition": opposition == "palm",
        "dowel_mm": float(result.condition.split("-")[1]) * 10.0,
        "peak_aperture_mm": sm.get("peak_aperture_mm"),
        "premature_enclose": bool(fraction is not None and fraction < PREMATURE_FRACTION),
        "enclose_transport_fraction": fraction,
        "enclose_lead_s": lead,
        "contacts_before_preshape": sm.get("contacts_before_preshape"),
        "orientation_error_rad": sm.get("orientation_error_at_contact_rad"),
        "grasp_command": ev.get("grasp_command") is not None,
        "reach_released": ev.get("reach_onset") is not None,
        "reach_latency_s": sm.get("reach_latency_s"),
        "contact": ev.get("contact") is not None,
        "released": bool(out.get("released")),
        "withdrew": bool(out.get("withdrew")),
    }


def run_lesion_trial(spec: RunSpec) -> dict[str, Any]:
    """Sweep run function: one trial of ``spec.condition`` on the lesioned shipped circuit."""
    from cortexmodel.circuit import lesion
    from cortexmodel.experiments.runner import trial_params
    from cortexmodel.sim import run_trial

    circuit = shipped_circuit()
    for area, severity in spec.lesions:
        circuit = lesion(circuit, area, severity)
    result = run_trial(
        spec.condition, circuit=circuit, seed=spec.seed, params=trial_params(dict(spec.parameters))
    )
    return trial_metrics(result)


@lru_cache(maxsize=1)
def shipped_circuit():
    """The shipped intact circuit, loaded once per process (lesions never change it)."""
    from cortexmodel.circuit import load_circuit

    return load_circuit()


def _mean(values: Iterable) -> float | None:
    arr = np.array([float(v) for v in values if v is not None], dtype=float)
    return float(arr.mean()) if arr.size else None


def aggregate(rows: list[Mapping[str, Any]]) -> dict[str, float | None]:
    """Aggregate per-trial metrics (:func:`trial_metrics`) of one lesion set."""
    agg: dict[str, float | None] = {"n_trials": float(len(rows))}
    for key in (
        "success",
        "pad_opposition",
        "palm_opposition",
        "premature_enclose",
        "grasp_command",
        "reach_released",
        "contact",
    ):
        agg[key] = _mean(r[key] for r in rows)
    touched = [r for r in rows if r["contact"]]
    for key in ("released", "withdrew"):  # only defined where the hand reached the object
        agg[key] = _mean(r[key] for r in touched)
    for key in (
        "peak_aperture_mm",
        "enclose_lead_s",
        "contacts_before_preshape",
        "orientation_error_rad",
        "reach_latency_s",
    ):
        agg[key] = _mean(r[key] for r in rows)
    by_length: dict[float, list[float]] = {}
    for r in rows:
        if r["peak_aperture_mm"] is not None:  # the preshape peaks before contact, success or not
            by_length.setdefault(r["dowel_mm"], []).append(float(r["peak_aperture_mm"]))
    sds = [float(np.std(v, ddof=1)) for v in by_length.values() if len(v) >= 2]
    agg["peak_aperture_sd_mm"] = float(np.mean(sds)) if sds else None
    if 40.0 in by_length and 80.0 in by_length:
        agg["aperture_scaling"] = (np.mean(by_length[80.0]) - np.mean(by_length[40.0])) / 40.0
    else:
        agg["aperture_scaling"] = None
    return agg


@dataclass(frozen=True)
class FindingRule:
    """How one literature finding is decided: the metric, the rule, and its deficit score."""

    expected: str
    metric: str
    decide: Callable[[Mapping, Mapping], bool | None]
    describe: Callable[[Mapping, Mapping], str]
    score: Callable[[Mapping, Mapping], float | None]


def _f(x, digits=2):
    return "n/a" if x is None else f"{x:.{digits}f}"


def _drop(metric: str, intact: Mapping, lesioned: Mapping) -> float | None:
    a, b = intact.get(metric), lesioned.get(metric)
    return None if a is None or b is None else a - b


def _rise(metric: str, intact: Mapping, lesioned: Mapping) -> float | None:
    d = _drop(metric, intact, lesioned)
    return None if d is None else -d


def _at_least(x, threshold) -> bool | None:
    return None if x is None else bool(x >= threshold)


def _both(*values):
    if any(v is None for v in values):
        return None
    return all(values)


def _scaling_loss(i, lsn):
    a, b, sa, sb = (
        i.get("aperture_scaling"),
        lsn.get("aperture_scaling"),
        i.get("peak_aperture_sd_mm"),
        lsn.get("peak_aperture_sd_mm"),
    )
    lost = None if a is None or b is None or a <= 0 else 1.0 - b / a
    noisier = None if not sa or sb is None else sb / sa
    return lost, noisier


def _area5_preshape(i, lsn):
    lost, noisier = _scaling_loss(i, lsn)
    if lost is None and noisier is None:
        return None
    return bool((lost is not None and lost >= 0.5) or (noisier is not None and noisier >= 2.0))


#: Literature key -> rule. Thresholds: a fraction changes by at least 0.5 (half the trials),
#: an angle by at least 0.15 rad (the APA's own orientation tolerance), aperture scaling
#: halves or its variability doubles.
def _fraction_rule(
    expected: str, metric: str, change: str, what: str, threshold: float = 0.5
) -> FindingRule:
    """A finding decided by ``metric`` dropping (or rising) by ``threshold`` from intact."""
    delta = _drop if change == "drop" else _rise
    return FindingRule(
        expected,
        metric,
        lambda i, lsn: _at_least(delta(metric, i, lsn), threshold),
        lambda i, lsn: f"{what} {_f(i[metric])} intact, {_f(lsn[metric])} lesioned",
        lambda i, lsn: delta(metric, i, lsn),
    )


FINDINGS: dict[str, list[FindingRule]] = {
    "SMA": [
        _fraction_rule(
            "Enclose starts before the wrist is located (released grasp reflex)",
            "premature_enclose",
            "rise",
            "premature enclose",
        ),
        _fraction_rule(
            "the animal can no longer let go of the object (tactile following)",
            "released",
            "drop",
            "released at the end",
        ),
    ],
    "area5": [
        _fraction_rule(
            "tactile avoidance: the hand withdraws from the object on contact",
            "withdrew",
            "rise",
            "withdrew",
        ),
        FindingRule(
            "no kinesthetic preshape: the aperture no longer scales with the object, or "
            "relies on vision with more variability",
            "aperture_scaling",
            _area5_preshape,
            lambda i, lsn: (
                f"aperture scaling {_f(i['aperture_scaling'])} intact, "
                f"{_f(lsn['aperture_scaling'])} lesioned mm/mm; sd "
                f"{_f(i['peak_aperture_sd_mm'])} vs {_f(lsn['peak_aperture_sd_mm'])} mm"
            ),
            lambda i, lsn: _scaling_loss(i, lsn)[0],
        ),
    ],
    "periarcuate_APA": [
        _fraction_rule(
            "the fingers are not oriented to the object (orientation error at contact)",
            "orientation_error_rad",
            "rise",
            "orientation error (rad)",
            threshold=0.15,
        ),
    ],
    "pyramidal_tract_MI": [
        FindingRule(
            "no pad opposition (precision grip); only a whole-hand palm grasp survives",
            "pad_opposition",
            lambda i, lsn: _both(
                _at_least(_drop("pad_opposition", i, lsn), 0.5),
                _at_least(lsn.get("palm_opposition"), 0.5),
            ),
            lambda i, lsn: (
                f"pad {_f(i['pad_opposition'])} -> {_f(lsn['pad_opposition'])}, "
                f"palm {_f(i['palm_opposition'])} -> {_f(lsn['palm_opposition'])}"
            ),
            lambda i, lsn: _drop("pad_opposition", i, lsn),
        ),
    ],
    "motor_cortex_index_thumb_area": [
        _fraction_rule(
            "fine discriminating (pad) movements are lost",
            "pad_opposition",
            "drop",
            "pad opposition",
        ),
    ],
    "FEF": [
        _fraction_rule(
            "no approach vector is selected: the reach is not released",
            "reach_released",
            "drop",
            "reach released",
        ),
    ],
    "area7": [
        _fraction_rule(
            "no grasp command (model prediction, section VI.3)",
            "grasp_command",
            "drop",
            "grasp command",
        ),
    ],
}

#: Findings the model has no task for; reported as such, never faked.
UNTESTABLE = {
    "area3": "the model has no somatosensory discrimination task",
    "area1": "the model has no texture discrimination task",
    "area2": "the model has no shape or form discrimination task",
}


def literature_keys(areas: Iterable[str]) -> list[str]:
    """The ``lesion_literature`` keys of lesioned areas (from the area files), or the model's
    own prediction key (``area7``) for an area without an ablation study."""
    circuit = shipped_circuit()
    keys: list[str] = []
    for area in areas:
        spec = circuit.area(area)
        found = list(spec.lesion.literature) or ([spec.id] if spec.id in FINDINGS else [])
        keys += [k for k in found if k not in keys]
    return keys


def findings_for(areas: Iterable[str], intact: Mapping, lesioned: Mapping) -> list[dict]:
    """The findings of the lesioned areas, each with source, expected, observed, reproduced."""
    from cortexmodel.paths import load_reference

    literature = load_reference()["lesion_literature"]
    out = []
    for key in literature_keys(areas):
        source = literature.get(key, "model prediction (section VI.3, figure 40)")
        if key in UNTESTABLE:
            out.append(
                {
                    "source": key,
                    "literature": source,
                    "expected": source,
                    "observed": f"not measurable: {UNTESTABLE[key]}",
                    "metric": None,
                    "reproduced": False,
                    "testable": False,
                }
            )
            continue
        for rule in FINDINGS.get(key, []):
            decided = rule.decide(intact, lesioned)
            out.append(
                {
                    "source": key,
                    "literature": source,
                    "expected": rule.expected,
                    "observed": rule.describe(intact, lesioned),
                    "metric": rule.metric,
                    "reproduced": bool(decided) if decided is not None else False,
                    "testable": decided is not None,
                }
            )
    return out


def deficit_score(areas: Iterable[str], intact: Mapping, lesioned: Mapping) -> float:
    """One number per lesion for severity sweeps: the mean of its findings' deficit scores."""
    scores = [
        rule.score(intact, lesioned)
        for key in literature_keys(areas)
        for rule in FINDINGS.get(key, [])
    ]
    # a deficit is a loss: a lesion that does slightly better than intact (noise) scores 0
    scores = [max(0.0, s) for s in scores if s is not None]
    return float(np.mean(scores)) if scores else 0.0


def intact_findings(intact: Mapping) -> list[dict]:
    """The intact circuit shows none of the deficits."""
    checks = [
        ("grasps in pad opposition", "pad_opposition", intact.get("pad_opposition"), 1.0),
        ("releases the object at the end", "released", intact.get("released"), 1.0),
        ("reach released", "reach_released", intact.get("reach_released"), 1.0),
        (
            "no premature enclose",
            "premature_enclose",
            1 - (intact.get("premature_enclose") or 0),
            1.0,
        ),
        ("no withdrawal on contact", "withdrew", 1 - (intact.get("withdrew") or 0), 1.0),
    ]
    return [
        {
            "source": "intact",
            "expected": text,
            "metric": metric,
            "observed": f"{metric} = {_f(intact.get(metric))}",
            "reproduced": value is not None and value >= target,
            "testable": True,
        }
        for text, metric, value, target in checks
    ]
