"""Path estimation (thesis 3.5.1) and Table 3.1."""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import jumplab as jl
from jumplab import tables

finite = st.floats(-50, 50, allow_nan=False)
vec = st.tuples(finite, finite, finite)
times = st.floats(0.05, 5.0)


def test_table_3_1_every_cell_matches_thesis_to_two_decimals():
    cmp = tables.compare_table_3_1()
    assert len(cmp) == 15 * 17
    bad = cmp[~cmp.match]
    assert bad.empty, f"cells differ from the thesis:\n{bad}"


def test_table_3_1_example_row():
    row = tables.table_3_1().iloc[4]  # t_air = 0.5 s
    assert row.t_air == pytest.approx(0.5)
    assert (row.v0x, row.v0y, row.v0z) == pytest.approx((0, 2.5, 2))
    assert (row.ax, row.ay, row.az) == pytest.approx((0, 12.5, 10))


def test_table_3_1_rounds_rather_than_truncates():
    # t_air = 0.3: a_z = 16.666..., printed 16.67: the thesis rounded Table 3.1.
    printed = tables.thesis_table_3_1().az[2]
    ours = tables.table_3_1().az[2]
    assert printed == pytest.approx(round(ours, 2))
    assert printed != pytest.approx(tables.truncate(ours, 2))


@given(x0=vec, x=vec, t=times)
def test_takeoff_velocity_lands_on_target(x0, x, t):
    v0 = jl.takeoff_velocity(x, t, start=x0)
    pos, _ = jl.ballistic(x0, v0, t)
    np.testing.assert_allclose(pos, x, atol=1e-9 * (1 + np.abs(x).max() + np.abs(x0).max()))


@given(t=st.lists(times, min_size=1, max_size=20), tw=times)
def test_vectorized_over_times_equals_scalar_calls(t, tw):
    ts = np.array(t)
    v = jl.takeoff_velocity((0, 0, 1), ts)
    a = jl.windup_acceleration(v, tw)
    for i, ti in enumerate(t):
        np.testing.assert_allclose(v[i], jl.takeoff_velocity((0, 0, 1), ti), rtol=1e-12)
        np.testing.assert_allclose(a[i], jl.windup_acceleration(v[i], tw), rtol=1e-12)


@settings(max_examples=50)
@given(x0=vec, v0=vec, duration=st.floats(0.1, 5.0), n=st.integers(3, 60))
def test_ballistic_is_a_parabola_under_gravity(x0, v0, duration, n):
    ts = np.linspace(0.0, duration, n)
    dt = ts[1] - ts[0]
    pos, vel = jl.ballistic(x0, v0, ts)
    # constant second differences g dt^2 in every component: a parabola under g
    d2 = pos[2:] - 2 * pos[1:-1] + pos[:-2]
    scale = 1 + np.abs(pos).max()
    np.testing.assert_allclose(
        d2, np.broadcast_to(jl.GRAVITY * dt * dt, d2.shape), atol=1e-11 * scale
    )
    np.testing.assert_allclose(vel, np.asarray(v0) + np.outer(ts, jl.GRAVITY), atol=1e-9)


def test_windup_acceleration_with_initial_velocity():
    a = jl.windup_acceleration((0, 2.5, 2), 0.2, v_initial=(0, 0, 1))
    np.testing.assert_allclose(a, (0, 12.5, 5))


def test_kinetic_energy():
    assert jl.kinetic_energy(30.0, (0, 2.5, 2.0)) == pytest.approx(0.5 * 30 * (6.25 + 4))


@pytest.mark.parametrize(
    "call, name",
    [
        (lambda: jl.takeoff_velocity((0, 0, 1), 0.0), "t_air"),
        (lambda: jl.takeoff_velocity((0, 0, 1), -0.5), "t_air"),
        (lambda: jl.takeoff_velocity((0, np.nan, 1), 0.5), "target"),
        (lambda: jl.takeoff_velocity((0, 0, np.inf), 0.5), "target"),
        (lambda: jl.takeoff_velocity((0, 0), 0.5), "target"),
        (lambda: jl.windup_acceleration((0, 1, 1), 0.0), "t_windup"),
        (lambda: jl.windup_acceleration((0, 1, 1), -1), "t_windup"),
        (lambda: jl.ballistic((0, 0, 0), (0, 1, 0), -0.1), "t"),
        (lambda: jl.kinetic_energy(0.0, (0, 1, 0)), "mass"),
        (lambda: jl.kinetic_energy(-3.0, (0, 1, 0)), "mass"),
    ],
)
def test_bad_input_names_parameter_and_range(call, name):
    with pytest.raises(jl.JumpError) as info:
        call()
    assert isinstance(info.value, ValueError)
    msg = str(info.value)
    assert msg.startswith(name + " "), msg
    assert any(w in msg for w in ("range", "finite", "3-vector", "> 0", ">= 0")), msg
