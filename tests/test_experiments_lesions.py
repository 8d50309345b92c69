"""Lesion studies: the deficits of chapter VI follow from lesions, and grow with severity."""

import itertools
import json
import subprocess
import sys

import pytest

from cortexmodel.circuit import load_circuit
from cortexmodel.experiments.lesion_study import run_lesion_study, study_config
from cortexmodel.experiments.lesions import aggregate, deficit_score, findings_for, trial_metrics
from cortexmodel.experiments.sweep import load_sweep
from cortexmodel.paths import CONFIGS_DIR, load_reference

AREAS = ["area7", "area5", "FEF", "APA", "SMA", "MI"]


def small_base(**update):
    base = load_sweep(CONFIGS_DIR / "lesions.yaml")
    data = base.model_dump()
    data.update({"conditions": ("R-4-45-MM", "R-8-45-MM"), "trials_per_condition": 2, **update})
    return type(base).model_validate(data)


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    config = study_config(small_base(), [*AREAS, "SI"])
    return run_lesion_study(
        config, tmp_path_factory.mktemp("lesions"), jobs=2, progress=False, figures=False
    )


def reproduced(study, label):
    return {f["expected"]: f["reproduced"] for f in study["lesions"][label]["findings"]}


def test_intact_circuit_shows_no_deficit(study):
    assert all(f["reproduced"] for f in study["intact_findings"])
    intact = study["intact"]
    assert intact["success"] == 1.0 and intact["pad_opposition"] == 1.0
    assert intact["premature_enclose"] == 0.0 and intact["withdrew"] == 0.0


@pytest.mark.parametrize("label", AREAS)
def test_each_lesion_reproduces_its_finding(study, label):
    findings = study["lesions"][label]["findings"]
    assert findings, f"no finding attached to {label}"
    assert all(f["reproduced"] for f in findings), json.dumps(findings, indent=1)


def test_findings_cite_the_reference_literature(study):
    literature = load_reference()["lesion_literature"]
    for label in ["SMA", "area5", "APA", "MI", "FEF"]:
        for f in study["lesions"][label]["findings"]:
            assert f["source"] in literature
            assert f["literature"] == literature[f["source"]]


def test_si_findings_are_reported_as_untestable_not_faked(study):
    findings = study["lesions"]["SI"]["findings"]
    assert {f["source"] for f in findings} == {"area3", "area1", "area2"}
    assert not any(f["reproduced"] or f["testable"] for f in findings)


def test_mi_lesion_leaves_a_palm_grasp(study):
    mi = study["lesions"]["MI"]["metrics"]
    assert mi["pad_opposition"] == 0.0 and mi["palm_opposition"] > 0.5


def test_lesion_never_changes_the_shipped_circuit(study):
    from cortexmodel.experiments.lesions import shipped_circuit

    assert shipped_circuit().is_intact
    assert (
        shipped_circuit().graph().edges["SMA", "MI"]["gain"]
        == load_circuit().graph().edges["SMA", "MI"]["gain"]
    )


@pytest.mark.slow
def test_deficits_grow_monotonically_with_severity(tmp_path):
    severities = [0.0, 0.5, 1.0]
    config = study_config(small_base(trials_per_condition=1), AREAS)
    data = config.model_dump()
    data["severities"] = tuple(severities)
    config = type(config).model_validate(data)
    doc = run_lesion_study(config, tmp_path, jobs=2, progress=False, figures=False)
    for area in AREAS:
        scores = [
            deficit_score(
                [load_circuit().resolve(area)],
                doc["intact"],
                doc["lesions"][f"{area}@{s:g}"]["metrics"],
            )
            for s in severities
        ]
        assert scores[0] == pytest.approx(0.0, abs=1e-9), (area, scores)
        assert all(b >= a - 1e-9 for a, b in itertools.pairwise(scores)), (area, scores)
        assert scores[-1] > 0.0, (area, scores)


def test_aggregate_and_rules_on_hand_made_rows():
    def row(**kw):
        base = {
            "success": True,
            "opposition": "pad",
            "pad_opposition": True,
            "palm_opposition": False,
            "dowel_mm": 40.0,
            "peak_aperture_mm": 80.0,
            "premature_enclose": False,
            "enclose_lead_s": -0.1,
            "contacts_before_preshape": 0,
            "orientation_error_rad": 0.05,
            "grasp_command": True,
            "reach_released": True,
            "reach_latency_s": 0.2,
            "contact": True,
            "released": True,
            "withdrew": False,
        }
        base.update(kw)
        return base

    intact = aggregate(
        [row(), row(dowel_mm=80.0, peak_aperture_mm=120.0), row(peak_aperture_mm=82.0)]
    )
    assert intact["aperture_scaling"] == pytest.approx((120.0 - 81.0) / 40.0)
    assert intact["peak_aperture_sd_mm"] == pytest.approx(2**0.5)
    sma = aggregate(
        [
            row(premature_enclose=True, released=False),
            row(premature_enclose=True, released=False, dowel_mm=80.0),
        ]
    )
    marks = [f["reproduced"] for f in findings_for(["SMA"], intact, sma)]
    assert marks == [True, True]
    mild = aggregate([row(premature_enclose=True), row()])
    assert [f["reproduced"] for f in findings_for(["SMA"], intact, mild)] == [True, False]
    never = aggregate([row(contact=False, released=False, success=False)])
    assert never["released"] is None  # letting go is undefined without a grasp


def test_trial_metrics_keys_of_a_real_trial():
    from cortexmodel.sim import run_trial

    m = trial_metrics(run_trial("R-4-45-MM", seed=0))
    assert m["success"] and m["pad_opposition"] and m["released"] and not m["withdrew"]
    assert m["enclose_transport_fraction"] is not None and not m["premature_enclose"]
    assert m["orientation_error_rad"] is not None and m["orientation_error_rad"] < 0.15


def test_cli_lesion_sma_marks_the_finding_reproduced(tmp_path):
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "cortexmodel.cli",
            "lesion",
            "SMA",
            "--json",
            "--out",
            str(tmp_path / "les"),
            "--jobs",
            "2",
        ],
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert proc.returncode == 0, proc.stderr
    doc = json.loads(proc.stdout)
    assert set(doc) >= {"intact", "lesions"}
    sma = doc["lesions"]["SMA"]
    assert sma["findings"] and all(f["reproduced"] for f in sma["findings"])
    assert {"source", "expected", "observed", "reproduced"} <= set(sma["findings"][0])
    for name in (
        "metrics.csv",
        "findings.csv",
        "report.md",
        "lesions.json",
        "summary.csv",
        "figures/lesion_SMA.png",
    ):
        assert (tmp_path / "les" / name).is_file(), name


def test_cli_unknown_area_is_a_named_error(tmp_path):
    proc = subprocess.run(
        [sys.executable, "-m", "cortexmodel.cli", "lesion", "area99", "--out", str(tmp_path / "x")],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2 and "Traceback" not in proc.stderr and "area99" in proc.stderr
