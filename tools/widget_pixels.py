"""The pixels of every live-widget picture of notebooks 01-07, to compare two trees (issue 14).

Each notebook source is run (``jumplab.bench_widgets``' way: Agg, no browser), then each
control of each live widget is stepped three times; every picture drawn is decoded and
its RGBA pixels hashed (SHA-256), with its shape and CSS width. A speed-up of the
pictures (``jumplab.widget_png``, the figures moved in place) must leave the list equal:

    PYTHONPATH=/path/to/main python tools/widget_pixels.py main.json
    PYTHONPATH=. python tools/widget_pixels.py ours.json
    python tools/widget_pixels.py --compare main.json ours.json

(the session of 2026-12-22: 108 pictures, none differs). Pixels, not PNG bytes: the
encoder may change, the picture may not.
"""

from __future__ import annotations

import hashlib
import io
import json
import sys


def pictures() -> list:
    """[notebook, shape, sha256 of the RGBA pixels, CSS width] of every picture drawn."""
    import matplotlib

    matplotlib.use("Agg")
    import numpy as np
    from PIL import Image

    from jumplab import bench_widgets, widgets

    out, current = [], {}
    render = widgets._render

    def spy(value, memo=None):
        drawn = render(value, memo)
        if drawn[0] is not None:
            px = np.asarray(Image.open(io.BytesIO(drawn[0])).convert("RGBA"))
            digest = hashlib.sha256(px.tobytes()).hexdigest()
            out.append([current["notebook"], list(px.shape), digest, drawn[1]])
        return drawn

    widgets._render = spy
    try:
        for path in sorted(bench_widgets.NOTEBOOKS.glob("0[1-7]_*.py")):
            current["notebook"] = path.stem
            for box in bench_widgets._run_notebook(path)["live"]:
                for control in box.controls.values():
                    for _ in range(3):
                        if not bench_widgets._step(control):
                            break
    finally:
        widgets._render = render
    return out


def main(argv) -> int:
    if argv[:1] == ["--compare"] and len(argv) == 3:
        a, b = (json.loads(open(p).read()) for p in argv[1:])
        differ = [i for i, (x, y) in enumerate(zip(a, b)) if x != y]
        print(f"{len(a)} and {len(b)} pictures; {len(differ)} differ: {differ[:20]}")
        return int(bool(differ) or len(a) != len(b))
    if len(argv) != 1:
        print(__doc__)
        return 2
    found = pictures()
    with open(argv[0], "w") as f:
        json.dump(found, f)
    print(f"{len(found)} pictures -> {argv[0]}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
