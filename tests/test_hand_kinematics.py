"""Forward/inverse kinematics of VF1 and VF2, calibration to tables 10-13, bad hand files."""

import cmath
import math

import numpy as np
import pytest

from cortexmodel.errors import ValidationError
from cortexmodel.hand import (
    DEFAULT_HAND_PATH,
    index_forward,
    index_inverse,
    load_hand,
    thumb_forward,
    thumb_inverse,
    vf1_from_joints,
    vf2_from_joints,
)
from cortexmodel.paths import load_reference

HAND = load_hand(DEFAULT_HAND_PATH)


def _index_by_hand(mp, pip):
    """Second implementation with complex numbers: MP at (palm, 0), flexion counter-clockwise."""
    f = HAND.index
    z = complex(HAND.palm.palm_vector_mm, 0)
    z += f.proximal_mm * cmath.exp(1j * mp)
    z += f.middle_mm * cmath.exp(1j * (mp + pip))
    z += f.distal_mm * cmath.exp(1j * (mp + pip + f.dip_per_pip * pip))
    return z


def test_index_straight_along_palm():
    f = HAND.index
    length, angle = vf2_from_joints(HAND, 0.0, 0.0)
    assert length == pytest.approx(f.proximal_mm + f.middle_mm + f.distal_mm)
    assert angle == pytest.approx(math.pi)  # straight finger: VF2 opposite the MP->wrist vector


def test_index_mp_at_right_angle():
    f = HAND.index
    pose = index_forward(HAND, math.pi / 2, 0.0)
    total = f.proximal_mm + f.middle_mm + f.distal_mm
    assert pose.pad_mm == pytest.approx([HAND.palm.palm_vector_mm, total])
    assert pose.angle_rad == pytest.approx(math.pi / 2)


@pytest.mark.parametrize("mp_deg, pip_deg", [(0, 90), (30, 45), (-20, 10), (80, 100)])
def test_index_matches_complex_geometry(mp_deg, pip_deg):
    mp, pip = math.radians(mp_deg), math.radians(pip_deg)
    z = _index_by_hand(mp, pip)
    pose = index_forward(HAND, mp, pip)
    assert pose.pad_mm == pytest.approx([z.real, z.imag])
    v = z - HAND.palm.palm_vector_mm
    assert pose.length_mm == pytest.approx(abs(v))
    assert pose.angle_rad == pytest.approx(math.pi - cmath.phase(v))
    assert np.hypot(*pose.normal) == pytest.approx(1.0)


def test_thumb_straight_and_bent():
    t = HAND.thumb
    a = math.radians(40)
    pose = thumb_forward(HAND, a, 0.0)
    reach = t.metacarpal_mm + t.proximal_mm + t.distal_mm
    c = complex(*t.cm_joint_mm)
    tip = c + reach * cmath.exp(1j * a)
    assert pose.pad_mm == pytest.approx([tip.real, tip.imag])
    assert pose.length_mm == pytest.approx(abs(tip))  # VF1 from the wrist (table 10)
    assert pose.angle_rad == pytest.approx(cmath.phase(tip))
    b = math.radians(50)  # flexion turns the thumb clockwise, IP coupled to MP
    tip = (c + t.metacarpal_mm * cmath.exp(1j * a) + t.proximal_mm * cmath.exp(1j * (a - b))
           + t.distal_mm * cmath.exp(1j * (a - b - t.ip_per_mp * b)))
    length, angle = vf1_from_joints(HAND, a, b)
    assert (length, angle) == pytest.approx((abs(tip), cmath.phase(tip)))


def test_inverse_round_trip():
    rng = np.random.default_rng(3)
    t, f = HAND.thumb, HAND.index
    cm = rng.uniform(t.cm.min_rad, t.cm.max_rad, 200)
    mp = rng.uniform(t.mp.min_rad, t.mp.max_rad, 200)
    pose = thumb_forward(HAND, cm, mp)
    cm2, mp2, ok = thumb_inverse(HAND, pose.angle_rad, pose.length_mm)
    assert ok.all()
    assert np.allclose(cm2, cm, atol=1e-5) and np.allclose(mp2, mp, atol=1e-5)
    a = rng.uniform(f.mp.min_rad, f.mp.max_rad, 200)
    p = rng.uniform(f.pip.min_rad, f.pip.max_rad, 200)
    pose = index_forward(HAND, a, p)
    a2, p2, ok = index_inverse(HAND, pose.angle_rad, pose.length_mm)
    assert ok.all()
    assert np.allclose(a2, a, atol=1e-5) and np.allclose(p2, p, atol=1e-5)


def test_inverse_outside_workspace_is_invalid():
    f = HAND.index
    too_long = f.proximal_mm + f.middle_mm + f.distal_mm + 5
    assert not index_inverse(HAND, 2.0, too_long)[2]
    assert not thumb_inverse(HAND, 0.4, 400.0)[2]


def test_workspace_covers_tables_10_to_13():
    ref = load_reference()
    for cond, row in ref["table10_vf1_length"].items():
        for when in ("initial", "peak", "final"):
            l1, a1 = row[when][0], ref["table11_vf1_angle"][cond][when][0]
            l2 = ref["table12_vf2_length"][cond][when][0]
            a2 = ref["table13_vf2_angle"][cond][when][0]
            assert thumb_inverse(HAND, a1, l1)[2], (cond, when, "VF1", l1, a1)
            assert index_inverse(HAND, a2, l2)[2], (cond, when, "VF2", l2, a2)


def _write_bad(tmp_path, old, new):
    text = DEFAULT_HAND_PATH.read_text()
    assert old in text
    path = tmp_path / "bad_hand.yaml"
    path.write_text(text.replace(old, new, 1))
    return path


@pytest.mark.parametrize("old, new, field", [
    ("metacarpal_mm: 50", "metacarpal_mm: -50", "thumb.metacarpal_mm"),
    ("pip: {min_deg: 0, max_deg: 100}", "pip: {min_deg: 110, max_deg: 100}", "index.pip"),
    ("ip_per_mp: 1.0", "ip_per_mp: 1.0\n  ip_by_mp: 1.0", "thumb.ip_by_mp"),
])
def test_bad_hand_file_names_field(tmp_path, old, new, field):
    path = _write_bad(tmp_path, old, new)
    with pytest.raises(ValidationError) as err:
        load_hand(path)
    assert err.value.field == field
    assert str(path) in str(err.value)
    if "min_deg: 110" in new:
        assert "min_deg (110.0) is above max_deg (100.0)" in str(err.value)
