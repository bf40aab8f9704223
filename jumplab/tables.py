"""The thesis's tables as pandas DataFrames, computed by jumplab, beside the printed values.

* :func:`table_3_1` - take-off velocity and windup acceleration against air time
  (thesis Table 3.1, section 3.5.1).
* :func:`table_3_2` - spring displacement, force and energy against joint angle
  (thesis Table 3.2, section 3.2.2).

The printed tables are kept verbatim (``THESIS_TABLE_3_1``, ``THESIS_TABLE_3_2``)
so that tests and notebooks can compare every cell. Two printing conventions
matter when comparing:

* Table 3.1 **rounds** to two decimals (t_air = 0.3 s gives v0z = 3.333..., printed
  3.33; a_z = 16.666..., printed 16.67).
* Table 3.2 **truncates** (theta = 160 deg gives s = 0.017365, printed 0.0173, and
  E = 30.15... ; theta = 150 deg is 2.618 rad, printed 2.61). :func:`truncate`
  reproduces that, and :func:`compare_table_3_2` lists every cell.
"""

from __future__ import annotations

import io

import numpy as np
import pandas as pd

from .kinematics import takeoff_velocity, windup_acceleration
from .muscles import displacement, elastic_energy, spring_force

__all__ = [
    "THESIS_TABLE_3_1",
    "THESIS_TABLE_3_2",
    "thesis_table_3_1",
    "thesis_table_3_2",
    "table_3_1",
    "table_3_2",
    "truncate",
    "printed_decimals",
    "compare_table_3_1",
    "compare_table_3_2",
]

#: Table 3.1 exactly as printed (tab-separated; inputs then outputs).
THESIS_TABLE_3_1 = """\
v0x\tv0y\tv0z\tx0x\tx0y\tx0z\txx\txy\txz\tgx\tgy\tgz\tt_air\tax\tay\taz\tt_windup
0\t0.5\t10\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t0.1\t0\t2.5\t50\t0.2
0\t1\t5\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t0.2\t0\t5\t25\t0.2
0\t1.5\t3.33\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t0.3\t0\t7.5\t16.67\t0.2
0\t2\t2.5\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t0.4\t0\t10\t12.5\t0.2
0\t2.5\t2\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t0.5\t0\t12.5\t10\t0.2
0\t3\t1.67\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t0.6\t0\t15\t8.33\t0.2
0\t3.5\t1.43\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t0.7\t0\t17.5\t7.14\t0.2
0\t4\t1.25\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t0.8\t0\t20\t6.25\t0.2
0\t4.5\t1.11\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t0.9\t0\t22.5\t5.56\t0.2
0\t5\t1\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t1\t0\t25\t5\t0.2
0\t5.5\t0.91\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t1.1\t0\t27.5\t4.55\t0.2
0\t6\t0.83\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t1.2\t0\t30\t4.17\t0.2
0\t6.5\t0.77\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t1.3\t0\t32.5\t3.85\t0.2
0\t7\t0.71\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t1.4\t0\t35\t3.57\t0.2
0\t7.5\t0.67\t0\t0\t0\t0\t0\t1\t0\t-10\t0\t1.5\t0\t37.5\t3.33\t0.2
"""

#: Table 3.2 exactly as printed (x is the spring displacement s, in m).
THESIS_TABLE_3_2 = """\
k\tr\ttheta_deg\ttheta_rad\tx\tF\tE
200000\t0.05\t170\t2.96\t0.0087\t1743.11\t7.59
200000\t0.05\t160\t2.79\t0.0173\t3472.96\t30.15
200000\t0.05\t150\t2.61\t0.0258\t5176.38\t66.98
200000\t0.05\t140\t2.44\t0.0342\t6840.40\t116.97
200000\t0.05\t130\t2.26\t0.0422\t8452.36\t178.60
200000\t0.05\t120\t2.09\t0.05\t10000\t250
200000\t0.05\t110\t1.91\t0.0573\t11471.5\t328.98
200000\t0.05\t100\t1.74\t0.0642\t12855.7\t413.17
200000\t0.05\t90\t1.57\t0.0707\t14142.1\t500
20000\t0.05\t170\t2.96\t0.0087\t174.311\t0.75
20000\t0.05\t160\t2.79\t0.0173\t347.296\t3.01
20000\t0.05\t150\t2.61\t0.0258\t517.638\t6.69
20000\t0.05\t140\t2.44\t0.0342\t684.040\t11.69
20000\t0.05\t130\t2.26\t0.0422\t845.236\t17.86
20000\t0.05\t120\t2.09\t0.05\t1000\t25
20000\t0.05\t110\t1.91\t0.0573\t1147.15\t32.89
20000\t0.05\t100\t1.74\t0.0642\t1285.57\t41.31
20000\t0.05\t90\t1.57\t0.0707\t1414.21\t50
24000\t0.05\t90\t1.57\t0.0707\t1697.05\t60
16000\t0.05\t90\t1.57\t0.0707\t1131.37\t40
40000\t0.05\t90\t1.57\t0.0707\t2828.42\t100
"""


def _read(text: str, as_str: bool) -> pd.DataFrame:
    return pd.read_csv(io.StringIO(text), sep="\t", dtype=str if as_str else float)


def thesis_table_3_1(as_str: bool = False) -> pd.DataFrame:
    """Table 3.1 as printed in the thesis (strings with ``as_str=True``, else floats)."""
    return _read(THESIS_TABLE_3_1, as_str)


def thesis_table_3_2(as_str: bool = False) -> pd.DataFrame:
    """Table 3.2 as printed in the thesis (strings with ``as_str=True``, else floats)."""
    return _read(THESIS_TABLE_3_2, as_str)


def table_3_1(
    t_air=np.round(np.arange(1, 16) * 0.1, 10),
    target=(0.0, 0.0, 1.0),
    start=(0.0, 0.0, 0.0),
    gravity=(0.0, -10.0, 0.0),
    t_windup=0.2,
) -> pd.DataFrame:
    """Table 3.1 computed: v0 and a for each air time (thesis section 3.5.1).

    Defaults are the thesis's: x0 = 0, x = (0, 0, 1) m, g = (0, -10, 0) m/s^2,
    t_windup = 0.2 s, t_air = 0.1 ... 1.5 s. All rows are computed in one
    vectorized call. Columns follow the printed table (full precision here).
    """
    t = np.asarray(t_air, dtype=float)
    v0 = takeoff_velocity(target, t, start=start, gravity=gravity)
    a = windup_acceleration(v0, t_windup)
    n = t.shape[0]
    x0 = np.broadcast_to(np.asarray(start, float), (n, 3))
    x = np.broadcast_to(np.asarray(target, float), (n, 3))
    g = np.broadcast_to(np.asarray(gravity, float), (n, 3))
    cols = {}
    for name, arr in (("v0", v0), ("x0", x0), ("x", x), ("g", g)):
        for i, axis in enumerate("xyz"):
            cols[f"{name}{axis}" if name != "x" else f"x{axis}"] = arr[:, i]
    cols["t_air"] = t
    for i, axis in enumerate("xyz"):
        cols[f"a{axis}"] = a[:, i]
    cols["t_windup"] = np.full(n, float(t_windup))
    df = pd.DataFrame(cols)
    return df[list(thesis_table_3_1().columns)]


#: The (k, theta in degrees) rows of Table 3.2, in the printed order.
TABLE_3_2_ROWS = (
    [(200000.0, d) for d in range(170, 80, -10)]
    + [(20000.0, d) for d in range(170, 80, -10)]
    + [(24000.0, 90), (16000.0, 90), (40000.0, 90)]
)


def table_3_2(rows=TABLE_3_2_ROWS, r=0.05) -> pd.DataFrame:
    """Table 3.2 computed: displacement, force and energy per (k, theta) (section 3.2.2).

    ``x`` is the spring displacement s = 2 r cos(theta/2) in m, ``F`` the
    magnitude of the restoring force k s in N (the thesis prints it positive),
    ``E`` the elastic energy k s^2 / 2 in J. Full precision; see
    :func:`compare_table_3_2` for the printed digits.
    """
    k = np.array([row[0] for row in rows], dtype=float)
    deg = np.array([row[1] for row in rows], dtype=float)
    rad = np.deg2rad(deg)
    s = displacement(rad, r)
    return pd.DataFrame(
        {
            "k": k,
            "r": np.full_like(k, r),
            "theta_deg": deg,
            "theta_rad": rad,
            "x": s,
            "F": -spring_force(k, s),
            "E": elastic_energy(k, s),
        }
    )


def printed_decimals(text: str) -> int:
    """Number of decimals in a printed number, e.g. ``"1743.11"`` -> 2, ``"250"`` -> 0."""
    return len(text.split(".")[1]) if "." in text else 0


def truncate(value, decimals: int):
    """Truncate towards zero to ``decimals`` places, as the thesis printed Table 3.2.

    A guard of 1e-9 in the last kept place absorbs binary round-off, so that
    s = 0.05 (computed 0.05000000000000001 or 0.04999999999999999) truncates
    to 0.05 and not to 0.04.
    """
    scale = 10.0**decimals
    v = np.asarray(value, dtype=float) * scale
    return np.trunc(v + np.sign(v) * 1e-9) / scale


def _compare(thesis_str: pd.DataFrame, ours: pd.DataFrame, how: str) -> pd.DataFrame:
    records = []
    for col in thesis_str.columns:
        for i, text in enumerate(thesis_str[col]):
            d = printed_decimals(text)
            value = float(ours[col].iloc[i])
            shown = truncate(value, d) if how == "truncate" else np.round(value, d)
            records.append(
                {
                    "row": i,
                    "column": col,
                    "thesis": float(text),
                    "ours": value,
                    "ours_printed": float(shown),
                    "decimals": d,
                    "match": bool(np.isclose(shown, float(text), rtol=0, atol=1e-12)),
                }
            )
    return pd.DataFrame.from_records(records)


def compare_table_3_1() -> pd.DataFrame:
    """Every cell of Table 3.1: thesis value, ours, ours rounded as printed, match."""
    return _compare(thesis_table_3_1(as_str=True), table_3_1(), "round")


def compare_table_3_2() -> pd.DataFrame:
    """Every cell of Table 3.2: thesis value, ours, ours truncated as printed, match."""
    return _compare(thesis_table_3_2(as_str=True), table_3_2(), "truncate")
