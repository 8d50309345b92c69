"""The planner reproduces every worked example of chapter III (reference ``worked_examples``)."""

import json

import pytest

from cortexmodel.cli import main
from cortexmodel.errors import ValidationError
from cortexmodel.hand import DEFAULT_HAND_PATH, load_hand
from cortexmodel.opposition.planner import force_shares, plan
from cortexmodel.opposition.tasks import TASKS_DIR, load_task, task_files
from cortexmodel.paths import load_reference

EXAMPLES = load_reference()["worked_examples"]


def _plan(key):
    task = load_task(TASKS_DIR / f"{key}.yaml")
    assert task.worked_example == key
    return plan(task, load_hand(DEFAULT_HAND_PATH).finger_widths).as_dict()


def _norm_opps(opps):
    return [{"opposition": o["opposition"], "vf1": o["vf1"], "vf2": [str(g) for g in o["vf2"]]}
            for o in opps]


def test_one_task_file_per_worked_example():
    assert sorted(p.stem for p in task_files()) == sorted(EXAMPLES)


@pytest.mark.parametrize("key", sorted(EXAMPLES))
def test_worked_example(key):
    want, got = EXAMPLES[key], _plan(key)
    phases = [[o["opposition"] for o in ph["oppositions"]] for ph in got["phases"]]
    if "phases" in want:
        assert phases == want["phases"]
    else:
        assert len(phases) == 1
    if "oppositions" in want:
        if isinstance(want["oppositions"][0], dict):
            assert got["oppositions"] == _norm_opps(want["oppositions"])
        else:
            assert sorted(phases[0]) == sorted(want["oppositions"])
    if "vf1" in want:
        assert got["oppositions"][0]["vf1"] == want["vf1"]
    if "vf2" in want:
        if isinstance(want["vf2"], list):
            assert got["oppositions"][0]["vf2"] == [str(g) for g in want["vf2"]]
        else:  # "finger pads": VF2 is made of finger pads, in pad opposition
            assert got["oppositions"][0]["opposition"] == "pad"
            assert got["oppositions"][0]["vf2"][0][0] == "2"
    if "vf3" in want:
        ref_vf3 = want["vf3"] if isinstance(want["vf3"], list) else [want["vf3"]]
        assert got["vf3"] == [str(g) for g in ref_vf3]


def test_hazelton_shares_sum_to_one_and_drive_pad_fingers():
    shares = force_shares()
    assert sum(shares.values()) == pytest.approx(1.0)
    got = _plan("place_cylinder")
    assert got["oppositions"][0]["vf2"] == ["2-3"]  # index alone (25 %) is not enough for 4 N
    assert any("Hazelton" in r for r in got["reasons"])


def test_plan_cli_json(capsys):
    assert main(["plan", str(TASKS_DIR / "screwdriver_medium.yaml"), "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(out) >= {"oppositions", "vf3", "phases", "reasons"}
    assert out["oppositions"] == _norm_opps(EXAMPLES["screwdriver_medium"]["oppositions"])
    assert any(r.startswith("[use] R4") for r in out["reasons"])


BASE = """
name: bad
surfaces:
  - {name: a, length_mm: LEN}
  - {name: b, length_mm: 50}
opposition_vectors:
  - {name: v, between: [a, b], magnitude_mm: 30}
phases:
  - {name: lift}
allowed_oppositions: [ALLOWED]
"""


@pytest.mark.parametrize("length, allowed, field", [
    ("-5", "pad", "surfaces[0].length_mm"),
    ("50", "grip", "allowed_oppositions[0]"),
])
def test_bad_task_file_names_field(tmp_path, length, allowed, field):
    path = tmp_path / "bad.yaml"
    path.write_text(BASE.replace("LEN", length).replace("ALLOWED", allowed))
    with pytest.raises(ValidationError) as err:
        load_task(path)
    assert err.value.field == field
    assert str(path) in str(err.value)
    if allowed == "grip":
        assert err.value.allowed == ["pad", "palm", "side"]


def test_bad_task_file_cli(tmp_path, capsys):
    path = tmp_path / "bad.yaml"
    path.write_text(BASE.replace("LEN", "50").replace("ALLOWED", "pad").replace("[a, b]", "[a, c]"))
    assert main(["plan", str(path)]) == 2
    assert "unknown surface 'c'" in capsys.readouterr().err
