"""Live widgets: they redraw on change and show bad values as a sentence, never a traceback."""

import ipywidgets as w
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import jumplab as jl  # noqa: E402


def flight(distance, t_air):
    v0 = jl.takeoff_velocity((0, 0, distance), t_air)
    fig, ax = plt.subplots()
    ax.plot([0, v0[2]], [0, v0[1]])
    return fig


def test_redraws_when_a_control_moves():
    box = jl.widgets.live(
        flight, distance=w.FloatSlider(1.0), t_air=w.FloatSlider(0.5, min=0, max=2)
    )
    first = box.image.value
    assert first[:8] == b"\x89PNG\r\n\x1a\n" and box.message.value == ""
    box.controls["distance"].value = 2.0
    assert box.image.value != first
    assert repr(box) == "<jumplab live widget: distance, t_air>"


def test_bad_value_shows_the_error_text_and_keeps_the_last_picture():
    box = jl.widgets.live(
        flight, distance=w.FloatSlider(1.0), t_air=w.FloatSlider(0.5, min=0, max=2)
    )
    last = box.image.value
    box.controls["t_air"].value = 0.0  # the slider's minimum is not a valid air time
    assert "JumpError" in box.message.value and "t_air must be &gt; 0" in box.message.value
    assert box.image.value == last
    box.controls["t_air"].value = 0.5
    assert box.message.value == ""


def test_unreachable_target_is_reported_not_raised():
    ch = jl.thesis_character()

    def jump(distance):
        r = jl.simulate(ch, jl.JumpSpec(target=(0, 0, distance)))
        if r.status != "landed":
            raise jl.JumpError(f"{r.status}: {r.reason}")
        return r.reason

    box = jl.widgets.live(jump, distance=w.FloatSlider(1.0, min=0.5, max=12))
    assert "Landed" in box.html.value and box.message.value == ""
    box.controls["distance"].value = 10.0
    assert "infeasible" in box.message.value and "J of kinetic energy" in box.message.value


def test_tables_and_captions():
    import pandas as pd

    box = jl.widgets.live(
        lambda n: pd.DataFrame({"x": np.arange(n)}), n=w.IntSlider(3, min=1, max=5)
    )
    assert "<table" in box.html.value and box.image.layout.display == "none"
    box2 = jl.widgets.live(lambda a: (flight(1.0, 0.5), f"caption {a}"), a=w.IntSlider(2))
    assert "caption 2" in box2.message.value
