"""Helpers of notebook 13, the human adult's jump (issue 11).

Everything the notebook shows is computed here from the simulation, cached so each
runs once per kernel: the stored onset pushes (:data:`jumplab.dynamics.adult_sim.STORED`,
with the arm swing and with the arms held) pushed by
:func:`jumplab.dynamics.adult_push.push` and measured by
:func:`jumplab.dynamics.adult_jump.metrics`, the whole dynamic jump
(:func:`jumplab.simulate`) and the table "ours vs published" with the published values
and their citations from :mod:`jumplab.human_data`.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
import pandas as pd

from .. import human_data
from ..adult import adult_character
from ..character import thesis_character
from ..controller import JumpSpec, simulate
from ..dynamics import adult_sim
from ..dynamics.adult_jump import compare, metrics
from ..dynamics.adult_push import push

__all__ = [
    "character",
    "chain",
    "pushes",
    "measured",
    "comparison",
    "jump",
    "thesis_jump",
    "arm_gain",
    "deepest_angles",
    "longest",
    "longest_table",
    "reach_map",
    "TARGET",
    "MAP_EFFORTS",
]

#: The target of the notebook's whole jump, m ahead of the start.
TARGET = 1.0
#: The efforts of :func:`reach_map`'s fixed grid (its hip flexions:
#: :data:`jumplab.dynamics.adult_sim.LANDING_HIPS`).
MAP_EFFORTS = (0.9, 0.95, 1.0)


@lru_cache(maxsize=1)
def character():
    """The 73 kg, 1.75 m adult with the thesis's springs at k = 2000 N/m (the stored pushes'
    adult: at the default 20000 the springs alone lift more than it weighs)."""
    return adult_character(k=2000.0)


@lru_cache(maxsize=1)
def chain():
    """The adult's planted chain (:func:`jumplab.dynamics.adult_sim.chain_of`)."""
    return adult_sim.chain_of(character())


@lru_cache(maxsize=1)
def pushes() -> dict:
    """The two stored pushes, recorded: ``{"arms": AdultPush, "held": AdultPush}``."""
    c = chain()
    return {
        key: push(c, adult_sim.controls_of(adult_sim.STORED[key]), dt=adult_sim.STEP, record=True)
        for key in ("arms", "held")  # the far push is the reach map's (reach_map)
    }


def measured() -> dict:
    """:func:`~jumplab.dynamics.adult_jump.metrics` rows of both pushes (pandas Series)."""
    return {k: metrics(v, chain()).iloc[0] for k, v in pushes().items()}


def arm_gain() -> float:
    """How much farther the CoM flies with the arm swing than with the arms held, %."""
    m = measured()
    return float(100 * (m["arms"]["com_distance"] / m["held"]["com_distance"] - 1))


def deepest_angles() -> dict:
    """Ankle dorsiflexion, knee and hip flexion at the deepest crouch of the arm-swing push,
    deg."""
    m = measured()["arms"]
    return {j: float(m[f"deepest_{j}"]) for j in ("ankle", "knee", "hip")}


@lru_cache(maxsize=1)
def jump():
    """The adult's whole jump at :data:`TARGET` in ``physics="dynamic"``."""
    return simulate(character(), JumpSpec(target=(0, 0, TARGET), physics="dynamic"))


@lru_cache(maxsize=1)
def thesis_jump():
    """The thesis character's kinematic jump to the same target, for the 3-D comparison."""
    return simulate(thesis_character(), JumpSpec(target=(0, 0, TARGET)))


def _spin(res) -> float:
    """The push's angular momentum about the CoM at take-off, kg m^2/s (forward > 0)."""
    return float(res.angular_momentum[0, 0])


def _order(m) -> str:
    """The order in which the hip, knee and ankle start to extend (their greatest flexion)."""
    times = {j: float(m[f"extension_{j}"]) for j in ("hip", "knee", "ankle")}
    return " -> ".join(sorted(times, key=times.get))


def comparison() -> pd.DataFrame:
    """ "Ours vs published": :func:`~jumplab.dynamics.adult_jump.compare` of the two pushes,
    with the toes-to-heels estimates, plus the take-off speed, the joint angles at the deepest crouch, the extension order
    in words and where the whole jump's feet touched down. Published values and citations
    from :mod:`jumplab.human_data`; what no source gave says "not found"."""
    m = measured()
    table = compare(m["arms"], m["held"], estimate=True)
    extra = [
        ("take-off speed, arms", m["arms"]["takeoff_speed"], "m/s"),
        ("take-off speed, arms held", m["held"]["takeoff_speed"], "m/s"),
        ("ankle dorsiflexion at the deepest crouch, arms", m["arms"]["deepest_ankle"], "deg"),
        ("hip flexion at the deepest crouch, arms", m["arms"]["deepest_hip"], "deg"),
        ("knee flexion at take-off, arms", m["arms"]["knee_at_takeoff"], "deg"),
        ("take-off angular momentum about the CoM, arms", _spin(pushes()["arms"]), "kg m^2/s"),
        ("take-off angular momentum about the CoM, held", _spin(pushes()["held"]), "kg m^2/s"),
    ]
    res = jump()
    if res.landing_point is not None:
        extra.append(("feet at touch-down, whole jump (ours)", res.landing_point[2], "m"))
    rows = pd.DataFrame(
        [(q, float(v), np.nan, np.nan, np.nan, u, "not found") for q, v, u in extra],
        columns=["quantity", "ours", "published", "low", "high", "unit", "source"],
    ).set_index("quantity")
    table = pd.concat([table, rows])
    table.loc["proximal-to-distal extension", "unit"] = f"1 ({_order(m['arms'])})"
    refs = human_data.SOURCES
    table["source"] = [
        s if s == "not found" else f"{s.split('; ')[0]}; {refs.get(s.split('; ')[-1], s)}"
        for s in table["source"]
    ]
    return table


@lru_cache(maxsize=1)
def longest() -> dict:
    """:func:`~jumplab.dynamics.adult_jump.metrics` rows of the longest pushes by the
    toes-to-heels estimate (:data:`jumplab.dynamics.adult_sim.STORED_ESTIMATE`, arms and
    held), pushed at :data:`~jumplab.dynamics.adult_sim.STEP`; with their take-off
    angular momentum (``L``, kg m^2/s)."""
    c = chain()
    out = {}
    for key, row in adult_sim.STORED_ESTIMATE.items():
        res = push(c, adult_sim.controls_of(row), dt=adult_sim.STEP)
        out[key] = metrics(res, c).iloc[0].copy()
        out[key]["L"] = _spin(res)
    return out


def longest_table() -> pd.DataFrame:
    """The longest standing jump (estimate) with the arms and held beside the published
    untrained jumps (:mod:`jumplab.human_data`), and what the arms add, %."""
    m = longest()
    rows = []
    for key, pub in (("arms", "slj_distance_arms"), ("held", "slj_distance_no_arms")):
        ref = human_data.get(pub)
        rows.append(
            (f"toes to heels, {key} (estimate)", m[key]["jump_distance"], ref.value, ref.low)
            + (ref.high, f"{ref.task}; {human_data.SOURCES.get(ref.source, ref.source)}")
        )
    gain = 100 * (m["arms"]["jump_distance"] / m["held"]["jump_distance"] - 1)
    ref = human_data.get("slj_arm_gain")
    rows.append(("distance gained by the arms, %", gain, ref.value, ref.low, ref.high, ref.task))
    cols = ["quantity", "ours", "published", "low", "high", "source"]
    return pd.DataFrame(rows, columns=cols).set_index("quantity")


@lru_cache(maxsize=1)
def reach_map() -> pd.DataFrame:
    """Which forward distances the adult's stored pushes land: one whole jump
    (:func:`jumplab.dynamics.adult_sim.attempt`) per effort of :data:`MAP_EFFORTS` and
    in-air hip flexion, for the arm-swing push with
    :data:`~jumplab.dynamics.adult_sim.LANDING_HIPS` and the far push with
    :data:`~jumplab.dynamics.adult_sim.FAR_HIPS` (a fixed grid, the pushes shared): where
    the feet touch down, m, and how the landing ends."""
    c, rows = chain(), []
    runs = (("arms", adult_sim.LANDING_HIPS), ("far", adult_sim.FAR_HIPS))
    for name, hips in runs:
        cache = {}
        for effort in MAP_EFFORTS:
            for hip in hips:
                a = adult_sim.attempt(c, adult_sim.STORED[name], effort, hip=hip, cache=cache)
                why = a["reason"].split(":")[0] if a["status"] != "landed" else ""
                deg = round(float(np.degrees(hip)))
                rows.append((name, effort, deg, a["distance"], a["status"], why))
    cols = ["push", "effort", "in-air hip flexion (deg)", "touch-down (m)", "landing", "why"]
    return pd.DataFrame(rows, columns=cols)
