"""The exercise checks accept right answers, reject wrong ones with a hint, and never crash."""

import numpy as np
import pytest

import jumplab as jl
from jumplab import checks


def stub(*args, **kwargs):
    raise NotImplementedError


def turn(u, v):
    return np.arctan2(u[0] * v[1] - u[1] * v[0], u @ v)


RIGHT = {
    checks.check_takeoff_velocity: lambda x, x0, t, g: (np.asarray(x) - x0) / t - np.asarray(g) * t / 2,
    checks.check_displacement: lambda th, r: 2 * r * np.cos(th / 2),
    checks.check_elastic_energy: lambda k, s: 0.5 * k * s * s,
    checks.check_planar_leg: lambda h, k: np.array([-0.42 * np.cos(h), -0.42 * np.sin(h),
        -0.42 * np.cos(h) - 0.43 * np.cos(h + k), -0.42 * np.sin(h) - 0.43 * np.sin(h + k)]),
    checks.check_center_of_mass: lambda p, m: (p * m[:, None]).sum(0) / m.sum(),
    checks.check_ccd_turn: lambda j, e, t: turn(np.subtract(e, j), np.subtract(t, j)),
    checks.check_candidates: lambda s, k, e: k - s <= e * k,
    checks.check_contact_time: lambda y0, vy, g, s: (-vy - np.sqrt(vy * vy - 2 * g * (y0 - s))) / g,
    checks.check_truncate: lambda v, d: jl.tables.truncate(v, d),
    checks.check_jacobian_transpose: lambda h, k, th, tk: checks._planar_jacobian_force(h, k, th, tk),
    checks.check_friction_needed: lambda f: np.inf if f[1] <= 0 else np.hypot(f[0], f[2]) / f[1],
}  # fmt: skip

WRONG = {
    checks.check_takeoff_velocity: (lambda x, x0, t, g: (np.asarray(x) - x0) / t, "gravity"),
    checks.check_displacement: (lambda th, r: 2 * r * np.cos(np.radians(th) / 2), "radians"),
    checks.check_elastic_energy: (lambda k, s: k * s * s, "1/2"),
    checks.check_center_of_mass: (lambda p, m: p.mean(0), "weight"),
    checks.check_ccd_turn: (lambda j, e, t: -RIGHT[checks.check_ccd_turn](j, e, t), "sign"),
    checks.check_candidates: (lambda s, k, e: np.abs(k - s) <= e * k, "absolute"),
    checks.check_truncate: (lambda v, d: round(v, d), "rounds"),
    checks.check_friction_needed: (lambda f: abs(f[2]) / f[1], "sideways"),
}  # fmt: skip


@pytest.mark.parametrize("check", list(RIGHT), ids=lambda c: c.__name__)
def test_right_answer_passes(check, capsys):
    assert check(RIGHT[check]) is True
    assert capsys.readouterr().out.startswith("Correct")


@pytest.mark.parametrize("check", list(RIGHT), ids=lambda c: c.__name__)
def test_stub_reports_not_implemented_without_raising(check, capsys):
    assert check(stub) is False
    assert "not implemented yet" in capsys.readouterr().out


@pytest.mark.parametrize("check", list(WRONG), ids=lambda c: c.__name__)
def test_common_mistake_gets_a_hint(check, capsys):
    func, word = WRONG[check]
    assert check(func) is False
    out = capsys.readouterr().out
    assert out.startswith("Not yet") and "Hint:" in out and word in out, out


def test_a_crashing_function_is_reported():
    assert checks.check_displacement(lambda th, r: 1 / 0) is False
