"""The pythreejs jump view draws, plays and re-simulates in a real JupyterLab (thesis ch. 4).

A notebook is generated at test time under ``tests/browser/_work`` (git-ignored, never
collected by nbval, deleted afterwards); it shows ``jumplab.viz.show(res,
interactive_target=True)``. Headless Chromium (swiftshader WebGL) then checks, on
screenshots of the canvas element:

* the character is drawn where the side camera should show it;
* after "play" two captures a few hundred ms apart differ and the character has moved;
* toggling the ghosts changes the picture;
* moving the target-distance slider re-simulates and the picture changes within 2 s
  (the latency is printed), and again (the first swap's leftovers are closed);
* a camera preset changes the view;
* no JavaScript error reaches the console.
"""

from __future__ import annotations

import io
import re
import time
from pathlib import Path

import nbformat
import numpy as np
import pytest

pytestmark = [pytest.mark.browser, pytest.mark.slow]

SCREENSHOTS = Path(__file__).resolve().parent / "screenshots"
RUN_TIMEOUT_MS = 180_000
WIDTH, HEIGHT = 640, 400
RESIM_LIMIT_S = 2.0

# Exact console texts that pythreejs 2.4.2 may log and that are harmless here. None is
# logged on JupyterLab 4.6 / ipywidgets 8.1.9 today; add exact texts with a reason.
KNOWN_HARMLESS_PYTHREEJS: tuple[str, ...] = ()

NOTEBOOK_CELLS = [
    "import jumplab\njumplab.check_environment()",
    (
        "import jumplab as jl\n"
        "ch = jl.thesis_character()\n"
        "spec = jl.JumpSpec(target=(0, 0, 1.2))\n"
        "res = jl.simulate(ch, spec)\n"
        f"view = jl.viz.show(res, interactive_target=True, character=ch, spec=spec,\n"
        f"                   width={WIDTH}, height={HEIGHT})\n"
        "view"
    ),
]


def _write_notebook(work):
    nb = nbformat.v4.new_notebook()
    nb.cells = [nbformat.v4.new_code_cell(src) for src in NOTEBOOK_CELLS]
    nb.metadata["kernelspec"] = {
        "name": "python3",
        "display_name": "Python 3",
        "language": "python",
    }
    path = work / "jump_view.ipynb"
    nbformat.write(nb, path)
    return path


def _capture(canvas, name=None) -> np.ndarray:
    from PIL import Image

    png = canvas.screenshot(timeout=15_000)
    if name:
        SCREENSHOTS.mkdir(parents=True, exist_ok=True)
        (SCREENSHOTS / f"viz_{name}.png").write_bytes(png)
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(np.int16)


def _character_mask(img) -> np.ndarray:
    """Pixels of the (blue) character; ground, grid, sky and markers are not blue."""
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    return (b - r > 40) & (b - g > 15) & (b > 80)


def _centroid(mask):
    ys, xs = np.nonzero(mask)
    return np.array([xs.mean(), ys.mean()])


def _changed(a, b, tol=24) -> int:
    return int((np.abs(a - b).max(axis=-1) > tol).sum())


def _wait_until(fn, timeout_s, interval_s=0.05):
    deadline = time.monotonic() + timeout_s
    while True:
        value = fn()
        if value is not None or time.monotonic() > deadline:
            return value
        time.sleep(interval_s)


def _wait_for_change(canvas, before, min_pixels, timeout_s, interval_s=0.05):
    """The first capture differing from ``before`` in more than ``min_pixels``, or None."""

    def changed():
        image = _capture(canvas)
        return image if _changed(before, image) > min_pixels else None

    return _wait_until(changed, timeout_s, interval_s)


def _stable(canvas, settle_s=0.4):
    """A capture after the picture stopped changing (bounded)."""
    prev = _capture(canvas)
    for _ in range(10):
        time.sleep(settle_s)
        cur = _capture(canvas)
        if _changed(prev, cur) == 0:
            return cur
        prev = cur
    raise AssertionError("the canvas kept changing while paused/stopped")


def _report(capsys, message):
    """Print past pytest's output capture, so the measurement shows in the CI log."""
    with capsys.disabled():
        print(f"\n[browser] {message}")


def test_jump_view_draws_plays_and_resimulates(page, lab, work_dir, capsys):
    path = _write_notebook(work_dir)
    try:
        lab.open_notebook(path.relative_to(path.parents[3]).as_posix(), workspace="viz")
        lab.run_command("notebook:run-all-cells")

        page.locator(".jp-OutputArea-output", has_text="jumplab environment OK").first.wait_for(
            state="attached", timeout=RUN_TIMEOUT_MS
        )
        # the view's canvas, or a traceback (fail at once with its text)
        page.wait_for_function(
            """() => !!document.querySelector('.jumplab-viewer .jumplab-canvas canvas') ||
                     !!document.querySelector('.jp-OutputArea-output[data-mime-type=' +
                                              '"application/vnd.jupyter.stderr"]')""",
            timeout=RUN_TIMEOUT_MS,
        )
        err = page.locator('.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]')
        assert err.count() == 0, "the notebook raised:\n" + err.first.inner_text()[-3000:]
        canvas = page.locator(".jumplab-viewer .jumplab-canvas canvas").first
        canvas.scroll_into_view_if_needed(timeout=10_000)
        canvas.wait_for(state="visible", timeout=30_000)
        viewer = page.locator(".jumplab-viewer").first

        def button(label):
            # (the accessible name also holds the icon glyph: match the text content)
            return viewer.locator("button").filter(has_text=re.compile(rf"^\s*{label}\s*$")).first

        # 1. the character is drawn, standing at the start (left part of the side view)
        img = _wait_until(
            lambda: (lambda im: im if _character_mask(im).sum() > 400 else None)(_capture(canvas)),
            30,
            0.5,
        )
        assert img is not None, "no character pixels on the canvas within 30 s"
        img = _stable(canvas)
        _capture(canvas, "initial")
        h, w = img.shape[:2]
        mask = _character_mask(img)
        cx, cy = _centroid(mask)
        assert 0.05 * w < cx < 0.6 * w, f"character centroid x={cx:.0f} of {w} px"
        assert 0.2 * h < cy < 0.95 * h, f"character centroid y={cy:.0f} of {h} px"
        assert "infeasible" not in viewer.inner_text()

        # 2. playback runs in the browser: the picture changes, the character moves
        button("play").click()
        time.sleep(0.3)
        a = _capture(canvas, "playing_a")
        time.sleep(0.5)
        b = _capture(canvas, "playing_b")
        assert _changed(a, b) > 100, "the picture did not change while playing"
        moved = np.linalg.norm(_centroid(_character_mask(a)) - _centroid(_character_mask(b)))
        assert moved > 2.0, f"the character moved only {moved:.1f} px in 0.5 s of playback"

        # 3. ghosts: pause, then toggling them changes the (still) picture
        button("pause").click()
        before = _stable(canvas)
        button("ghosts").click()
        after = _wait_for_change(canvas, before, 100, 5)
        assert after is not None, "toggling ghosts did not change the picture within 5 s"
        _capture(canvas, "ghosts")
        assert _character_mask(after).sum() > _character_mask(before).sum()

        # 4. the target-distance slider re-simulates; the picture changes within 2 s
        button("stop").click()
        before = _stable(canvas)
        slider = viewer.locator(
            ".widget-slider", has=page.locator(".widget-label", has_text="target distance")
        )
        handle = slider.locator(".noUi-handle").first
        handle.scroll_into_view_if_needed(timeout=10_000)
        handle.focus()
        page.keyboard.press("ArrowRight")  # +0.05 m: one re-simulation
        t0 = time.monotonic()
        after = _wait_for_change(canvas, before, 50, RESIM_LIMIT_S + 3, 0.02)
        latency = time.monotonic() - t0
        assert after is not None, "moving the target slider did not change the picture"
        _capture(canvas, "resimulated")
        _report(capsys, f"slider-to-redraw latency: {latency * 1000:.0f} ms")
        assert latency < RESIM_LIMIT_S, f"re-simulation took {latency:.2f} s to redraw"
        assert "1.25" in slider.inner_text()
        _report(capsys, viewer.locator(".widget-label", has_text="simulated in").first.inner_text())

        # a second re-simulation also closes the first one's leftover widgets
        before = _stable(canvas)
        handle.focus()
        page.keyboard.press("ArrowRight")
        after = _wait_for_change(canvas, before, 50, RESIM_LIMIT_S + 3)
        assert after is not None, "the second re-simulation did not change the picture"

        # 5. a camera preset switches the view
        before = _stable(canvas)
        button("top").click()
        after = _wait_for_change(canvas, before, 1000, 5)
        assert after is not None, "the top camera preset did not change the view"
        _capture(canvas, "top")

        errors = [e for e in lab.unexpected_js_errors() if e not in KNOWN_HARMLESS_PYTHREEJS]
        assert not errors, "unexpected JavaScript errors:\n" + "\n".join(errors)
    finally:
        path.unlink(missing_ok=True)
