"""Muscles as springs (thesis 3.2.2), Table 3.2 and the chapter-5 plausibility check."""

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

import jumplab as jl
from jumplab import muscles, tables

angles = st.floats(1e-6, np.pi)
widths = st.floats(1e-3, 1.0)


def test_table_3_2_every_cell_matches_thesis_after_truncation():
    cmp = tables.compare_table_3_2()
    assert len(cmp) == 21 * 7
    bad = cmp[~cmp.match]
    assert bad.empty, f"cells differ from the thesis:\n{bad}"


def test_table_3_2_was_truncated_not_rounded():
    # theta = 160 deg: s = 0.017365 printed 0.0173 (rounding would print 0.0174);
    # 150 deg is 2.618 rad printed 2.61.
    t = tables.table_3_2()
    assert t.x[1] == pytest.approx(0.017365, abs=1e-6)
    assert round(t.x[1], 4) == 0.0174
    assert tables.truncate(t.x[1], 4) == 0.0173
    assert tables.truncate(t.theta_rad[2], 2) == 2.61


def test_truncate_guards_binary_round_off():
    assert tables.truncate(0.05000000000000001, 2) == 0.05
    assert tables.truncate(0.04999999999999999, 2) == 0.05
    assert tables.truncate(1.2399, 2) == 1.23


@given(theta=angles, r=widths)
def test_law_of_sines_equals_half_angle_form(theta, r):
    a = muscles.displacement_law_of_sines(theta, r)
    b = muscles.displacement(theta, r)
    assert a == pytest.approx(b, rel=1e-9, abs=1e-12)
    assert b == pytest.approx(2 * r * np.cos(theta / 2), rel=1e-12, abs=1e-15)


@given(theta=angles, r=widths, k=st.floats(1.0, 1e10))
def test_energy_is_half_force_times_displacement(theta, r, k):
    s = muscles.displacement(theta, r)
    f = muscles.spring_force(k, s)
    assert f <= 0  # restoring
    assert muscles.elastic_energy(k, s) == pytest.approx(-0.5 * f * s, rel=1e-12)


def test_displacement_landmarks():
    assert muscles.displacement(np.pi) == pytest.approx(0, abs=1e-15)
    assert muscles.displacement(np.pi / 2) == pytest.approx(0.05 * np.sqrt(2))
    assert muscles.displacement(1e-9) == pytest.approx(0.1)


@given(theta=angles)
def test_bone_angle_and_utilization_from_positions(theta):
    centre = np.array([0.3, 1.0, -0.2])
    a = centre + 0.4 * np.array([0.0, 1.0, 0.0])
    b = centre + 0.5 * np.array([0.0, np.cos(theta), np.sin(theta)])
    assert muscles.bone_angle(centre, a, b) == pytest.approx(theta, abs=1e-9)
    assert muscles.utilization(centre, a, b) == pytest.approx((1 + np.cos(theta)) / 2, abs=1e-12)


def test_utilization_landmarks():
    c = np.zeros(3)
    assert muscles.utilization(c, (0, 1, 0), (0, -1, 0)) == pytest.approx(0)  # straight
    assert muscles.utilization(c, (0, 1, 0), (0, 0, 1)) == pytest.approx(0.5)  # right angle


def test_muscle_uses_bone_angle_not_stored_rotation():
    # Section 5.2's flaw: a straight joint (stored rotation 0) must store no energy.
    m = jl.Muscle("knee", "knee", "hip", "ankle", k=20000)
    c, up, down = np.zeros(3), np.array([0, 0.42, 0.0]), np.array([0, -0.43, 0.0])
    assert m.energy(c, up, down) == pytest.approx(0, abs=1e-20)
    side = np.array([0, 0, 0.43])
    assert m.energy(c, up, side) == pytest.approx(50.0)  # 90 deg: Table 3.2's 50 J


def test_muscle_force_plausibility_chapter_5():
    p = muscles.muscle_force_plausibility()
    assert p["muscle_depth_m"] == pytest.approx(0.1683)
    assert p["muscle_width_m"] == pytest.approx(0.1258)
    assert p["thesis_cross_section_m2"] == pytest.approx(0.021)
    assert p["thesis_extensor_area_cm2"] == pytest.approx(95)
    assert p["thesis_max_force_N"] == pytest.approx(2850)
    assert int(p["spring_force_N"]) == 1414
    assert round(p["k_matching_thesis_force"], -4) == 40000
    # unrounded, the same chain gives a little less
    assert 2790 < p["max_force_N"] < 2850


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: muscles.displacement(0.0), "theta"),
        (lambda: muscles.displacement(-0.1), "theta"),
        (lambda: muscles.displacement(np.pi + 0.01), "theta"),
        (lambda: muscles.displacement(np.nan), "theta"),
        (lambda: muscles.displacement(1.0, r=0.0), "r"),
        (lambda: muscles.displacement(1.0, r=-0.05), "r"),
        (lambda: muscles.spring_force(0.0, 0.01), "k"),
        (lambda: muscles.elastic_energy(-5.0, 0.01), "k"),
        (lambda: jl.Muscle("m", "a", "b", "c", k=0.0), "k of muscle m"),
        (lambda: jl.Muscle("m", "a", "b", "c", r=-1), "r of muscle m"),
        (lambda: jl.Muscle("m", "a", "b", "c", proximal_fraction=1.5), "proximal_fraction"),
    ],
)
def test_bad_input_names_parameter_and_range(call, name):
    with pytest.raises(jl.JumpError) as info:
        call()
    msg = str(info.value)
    assert msg.startswith(name), msg
    assert any(w in msg for w in ("range", "lie in", "finite", "> 0")), msg
