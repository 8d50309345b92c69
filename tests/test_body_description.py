"""The body file: the shipped subject loads, and bad files give errors naming file and field."""

import pytest
import yaml

from cortexmodel.body import JOINT_NAMES, build_arm, load_body
from cortexmodel.body.description import DEFAULT_BODY_FILE
from cortexmodel.errors import ValidationError


def _write(tmp_path, mutate):
    data = yaml.safe_load(DEFAULT_BODY_FILE.read_text())
    mutate(data)
    path = tmp_path / "body.yaml"
    path.write_text(yaml.safe_dump(data))
    return path


def test_shipped_body_loads_with_positive_lengths_and_ordered_limits():
    body = load_body()
    assert body.segments.upper_arm_mm > body.segments.forearm_mm > body.segments.palm_mm > 0
    arm = build_arm(body)
    assert arm.limits_rad.shape == (len(JOINT_NAMES), 2)
    assert (arm.limits_rad[:, 0] < arm.limits_rad[:, 1]).all()
    lo, hi = arm.reach_mm
    assert hi == pytest.approx(body.segments.upper_arm_mm + body.segments.forearm_mm)
    assert 0 < lo < hi


def test_building_does_not_change_the_description():
    body = load_body()
    before = body.model_dump()
    build_arm(body)
    assert body.model_dump() == before


@pytest.mark.parametrize(
    ("mutate", "field", "words"),
    [
        (lambda d: d["segments"].__setitem__("forearm_mm", -5.0), "segments.forearm_mm",
         "greater than 0"),
        (lambda d: d["joint_limits_rad"].__setitem__(
            "elbow_flexion", {"min_rad": 2.0, "max_rad": 0.5}),
         "joint_limits_rad.elbow_flexion", "must be below"),
        (lambda d: d["segments"].__setitem__("thumb_mm", 50.0), "segments.thumb_mm",
         "unknown field"),
        (lambda d: d["shoulder"].pop("acromion_x_mm"), "shoulder.acromion_x_mm", "missing"),
        (lambda d: d["segments"].__setitem__("palm_mm", "long"), "segments.palm_mm",
         "number"),
        (lambda d: d["joint_limits_rad"]["shoulder_abduction"].__setitem__("max_rad", 2.0),
         "joint_limits_rad", "singular"),
        (lambda d: d["markers"].__setitem__("forearm_marker_distance_mm", 900.0), None,
         "shorter than segments.forearm_mm"),
    ],
)
def test_bad_body_files_name_file_and_field(tmp_path, mutate, field, words):
    path = _write(tmp_path, mutate)
    with pytest.raises(ValidationError) as info:
        load_body(path)
    err = info.value
    assert err.file == str(path)
    if field is not None:
        assert err.field == field
    assert words in str(err)


def test_missing_and_broken_files(tmp_path):
    with pytest.raises(ValidationError, match="file not found"):
        load_body(tmp_path / "nope.yaml")
    bad = tmp_path / "bad.yaml"
    bad.write_text("segments: [1, 2\n")
    with pytest.raises(ValidationError, match="not valid YAML"):
        load_body(bad)
