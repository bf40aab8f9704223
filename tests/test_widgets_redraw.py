"""Live widgets' fast redraws (issue 14): the PNG writer, figures moved in place, kept jumps.

Each shortcut must give what the slow way gives: the same decoded pixels, the same
picture as a figure built anew, the same jump as a new simulation.
"""

import io

import matplotlib
import pytest

matplotlib.use("Agg")
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

import jumplab as jl  # noqa: E402
from jumplab import balance, ik, widget_png  # noqa: E402


def _pixels(png):
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGBA"))


@pytest.mark.parametrize("opaque", [True, False])
def test_the_png_writer_is_lossless_for_any_crop(opaque):
    """Random RGBA (every byte value, rows that repeat) and a crop of it (rows with a
    stride wider than the crop) decode to exactly the pixels given."""
    rng = np.random.default_rng(3)
    full = rng.integers(0, 256, size=(37, 53, 4), dtype=np.uint8)
    full[10:20] = full[9]  # repeated rows: the "Up" filter's zeros
    if opaque:
        full[..., 3] = 255
    for pixels in (full, full[5:30, 7:41]):
        png = widget_png.encode(pixels)
        decoded = Image.open(io.BytesIO(png))
        assert decoded.mode == "RGBA" and decoded.size == (pixels.shape[1], pixels.shape[0])
        assert np.array_equal(np.asarray(decoded), pixels)
    with pytest.raises(AssertionError):  # the check can fail: a changed pixel is seen
        changed = full.copy()
        changed[0, 0, 0] ^= 1
        assert np.array_equal(_pixels(widget_png.encode(changed)), full)


def _balance_inputs(ch, stance, dx, depth):
    sk = ch.skeleton
    pelvis = sk.offsets[0] + np.array([dx, -depth, -0.05])
    _, pos, _, _, _ = ik.solve_legs(ch, pelvis, stance, max_iter=100)
    return balance.character_balance(ch, pos[0]), pos[0]


def _png(fig):
    return _pixels(widget_png.png(fig, 2)[0])


def test_the_balance_picture_moved_in_place_is_the_one_drawn_anew():
    """Notebook 04's picture: moved to a new pose (deeper crouch: new y limits of the
    side view, a CoM elsewhere in the polygon) it has the pixels of a new picture."""
    from jumplab.lessons.balance import BalancePicture

    ch = jl.thesis_character()
    sk = ch.skeleton
    stance = ik.LegStance.from_pose(ch, sk.offsets[0], sk.rest_pose())
    moved = BalancePicture()
    first = _png(moved(ch, *_balance_inputs(ch, stance, 0.0, 0.1)))
    for dx, depth in ((0.1, 0.4), (-0.12, 0.25), (0.0, 0.1)):
        args = _balance_inputs(ch, stance, dx, depth)
        fig = moved(ch, *args)
        assert fig is moved.fig  # no new figure
        ours, anew = _png(fig), _png(BalancePicture()(ch, *args))
        assert ours.shape == anew.shape and np.array_equal(ours, anew), (dx, depth)
    assert np.array_equal(ours, first)  # back to the first pose: the first picture
    assert not np.array_equal(
        _png(BalancePicture()(ch, *_balance_inputs(ch, stance, 0.1, 0.4))), first
    )


def test_the_ik_picture_moved_in_place_is_the_one_drawn_anew():
    """Notebook 05's picture: two poses per view moved to others (a deep crouch, a
    pose out of reach) has the pixels of a new picture."""
    from jumplab.lessons.inverse_kinematics import PosesPicture

    ch = jl.thesis_character()
    sk = ch.skeleton
    stance = ik.LegStance.from_pose(ch, sk.offsets[0], sk.rest_pose())
    moved = PosesPicture()
    for x, depth in ((0.0, 0.25), (0.15, 0.6), (-0.2, 0.0), (0.05, 0.1)):
        pelvis = sk.offsets[0] + np.array([x, -depth, -0.05])
        _, pos, _, _, _ = ik.solve_legs(ch, pelvis, stance, max_iter=30)
        exact = jl.sampling.solve_legs_analytic(ch, pelvis, stance)[1][0]
        ours = _png(moved(ch, exact, pos[0]))
        anew = _png(PosesPicture()(ch, exact, pos[0]))
        assert ours.shape == anew.shape and np.array_equal(ours, anew), (x, depth)
        assert len(moved.fig.axes) == 2 and len(moved.fig.axes[0].lines) == 2 * 14


def test_the_thesis_jumps_are_kept_per_spring_and_spec():
    """07's jump widget: a spec asked for again is the kept result (the one simulate
    returns, bit for bit), another spec or spring constant is simulated."""
    from jumplab import physics_toggle as pt

    pair = pt.JumpPair(cache_size=2)
    spec = jl.JumpSpec(target=(0.0, 0.0, 1.0))
    first = pair.thesis(20000.0, spec)
    assert pair.thesis(20000, jl.JumpSpec(target=(0, 0, 1.0))) is first
    again = jl.simulate(jl.thesis_character(20000.0), spec)
    assert np.array_equal(first.animation.positions, again.animation.positions)
    other = pair.thesis(40000.0, spec)
    assert other is not first and pair.thesis(20000.0, jl.JumpSpec(target=(0, 0, 1.1))) is not first
    assert len(pair.thesis_results) == 2 and pair.thesis(20000.0, spec) is not first  # LRU


def test_a_grown_picture_drawn_at_the_last_box_has_the_pixels_of_a_tight_savefig():
    """A picture past its figure is drawn at the last picture's box when its own box
    gives the same crop (one draw), else the long way; either way it has exactly the
    pixels of savefig's tight crop, and a wrong guess pauses the guessing."""
    from matplotlib.figure import Figure

    def figure(y, label):
        fig = Figure(figsize=(3, 2))
        ax = fig.subplots()
        ax.plot([0, 1], [0, y])
        ax.set_ylim(0, 2)
        ax.text(1.3, 0.5, label, transform=ax.transAxes)  # outside: the picture grows
        return fig

    def tight(fig):
        buf = io.BytesIO()
        fig.savefig(buf, format="png", dpi=2 * fig.dpi, bbox_inches="tight")
        return _pixels(buf.getvalue())

    memo, draws = {}, []
    import matplotlib.figure as mfig

    draw = mfig.Figure.draw

    def counted(self, renderer):
        draws.append(1)
        return draw(self, renderer)

    mfig.Figure.draw = counted
    try:
        for y, label, guessed in (
            (1.0, "a label far outside", False),
            (1.5, "a label far outside", True),  # the same box: guessed, one draw
            (0.5, "a longer label, far outside", False),  # a wider box: the long way
            (1.0, "a longer label, far outside", False),  # paused after the wrong guess
        ):
            draws.clear()
            png, _ = widget_png.png(figure(y, label), 2, memo)
            drawn = len(draws)  # figure draws (laid out or drawn) of this picture
            assert memo["grows"] and np.array_equal(_pixels(png), tight(figure(y, label)))
            assert (drawn == 1) is guessed, (y, label, drawn)
        assert memo["skip"] == widget_png.GUESS_PAUSE - 1
    finally:
        mfig.Figure.draw = draw
