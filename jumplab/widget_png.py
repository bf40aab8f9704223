"""The live widgets' pictures (:mod:`jumplab.widgets`): a figure as a cropped PNG, fast.

A slider's redraw is mostly matplotlib laying out and drawing text and ticks (issue 14:
01-07 spent 50-300 ms of CPU a move, three quarters of it in the picture). Four things
matplotlib repeats on every new figure are done once here, and the PNG is written by
:func:`encode`, none of which changes a pixel (tests/test_widgets.py compares the pixels
with a plain draw's; the 108 pictures of notebooks 01-07 stepped by
``jumplab.bench_widgets`` kept their pixels):

* the Agg renderers of the last picture are kept (per thread: the figure's size and, for
  a picture that grows past its figure, savefig's), so matplotlib's cache of text
  extents, keyed by renderer, serves the next redraw: the tick labels, titles and labels
  a redraw repeats are not measured again;
* the shaping of a string (FreeType's layout of its glyphs, which depends only on the
  string, the font, its size and the dpi) is cached by those, so a repeated label is only
  rasterized; so are a font's heights (ascent, descent, line gap), asked for every text;
* an axis' ticks are computed once per state (view interval, the axes' place, locators and
  formatters) while one picture is drawn and measured: matplotlib recomputes them for the
  title's position, each label's position, the draw and the tight box (about 20 times a
  picture of two axes), with the same answer each time.
"""

from __future__ import annotations

import contextlib
import io
import math
import struct
import threading
import zlib

__all__ = ["png", "encode"]

#: Renderers kept per thread, by (width, height, dpi): the last picture's two (its
#: figure's size and, when it grows past it, savefig's; a live widget redraws at one
#: size; a renderer of a large picture holds tens of MB).
_MAX_RENDERERS = 2
#: Shaped strings kept (a string's layout is a few glyph records).
_MAX_LAYOUTS = 4096
#: Pictures drawn the long way (laid out, then drawn) after the last one's box was
#: guessed wrong (05's and 07's boxes move with every move; 04's stays).
GUESS_PAUSE = 8
#: zlib level of the pictures (1: fastest; a slider's picture is sent once, locally).
PNG_LEVEL = 1

_LOCAL = threading.local()


def png(fig, density, memo=None) -> tuple[bytes, int]:
    """The figure as a PNG at ``density`` device pixels per CSS pixel, cropped to its
    artists plus 0.1 in, and its width in CSS pixels (``figsize`` x ``dpi`` when uncropped).

    Like ``savefig(..., bbox_inches="tight")`` but drawn once instead of twice and
    written by :func:`encode`: about a third faster for a slider's redraw. A figure whose
    artists stick out of it falls back to ``savefig`` (which grows the canvas), given the
    tight box already measured (so it does not lay the figure out again), for its raw
    pixels, written by :func:`encode`: the same pixels as ``bbox_inches="tight"``.
    ``memo`` (a dict kept by a live widget) remembers whether the last picture grew and
    its box: then the figure is drawn at once at that box and its own box measured after;
    when it is the same crop (the same corner and size in pixels: a slider that moves a
    line, not the layout) the picture is done in one draw, else the figure is laid out
    (not drawn) before its tight box is measured and savefig draws it, and the guess
    pauses for :data:`GUESS_PAUSE` pictures."""
    css_dpi = fig.dpi
    fig.set_dpi(css_dpi * density)
    memo = {} if memo is None else memo
    try:
        with _ticks_once(fig):
            data, width = _png_at_dpi(fig, memo)
    finally:
        fig.set_dpi(css_dpi)
    return data, int(math.ceil(width / density))


def _png_at_dpi(fig, memo) -> tuple[bytes, int]:
    """(PNG bytes, width in device pixels) of ``fig`` at its current dpi (see :func:`png`)."""
    import numpy as np

    canvas = _canvas_class()(fig)
    if memo.get("grows", False) and "grown box" in memo and memo.get("skip", 0) == 0:
        # the last picture grew: draw at its box at once, then check that this figure's
        # own box is that one (savefig's pixels at the box the layout gives); else redo,
        # and do not guess for the next GUESS_PAUSE pictures (their boxes move)
        pixels = _grown_pixels(fig, canvas, memo["grown box"])
        if _same_crop(_grown_box(fig, canvas.get_renderer()), memo["grown box"], fig.dpi):
            return encode(pixels), pixels.shape[1]
        memo["skip"] = GUESS_PAUSE + 1
    memo["skip"] = max(0, memo.get("skip", 0) - 1)
    drawn = not memo.get("grows", False)
    if drawn:
        canvas.draw()
    else:
        renderer = canvas.get_renderer()
        with renderer._draw_disabled():  # lay out only (matplotlib's savefig does the same)
            fig.draw(renderer)
    tight = fig.get_tightbbox(canvas.get_renderer())
    box = tight.padded(0.1)
    w, h = int(round(fig.bbox.width)), int(round(fig.bbox.height))
    x0, y0 = int(np.floor(box.x0 * fig.dpi)), int(np.floor(box.y0 * fig.dpi))
    x1, y1 = int(np.ceil(box.x1 * fig.dpi)), int(np.ceil(box.y1 * fig.dpi))
    memo["grows"] = x0 < 0 or y0 < 0 or x1 > w or y1 > h
    if not memo["grows"]:
        memo.pop("grown box", None)
        memo.pop("skip", None)
    if memo["grows"]:
        memo["grown box"] = _grown_box(fig, None, tight)
        pixels = _grown_pixels(fig, canvas, memo["grown box"])
        return encode(pixels), pixels.shape[1]
    if not drawn:
        canvas.draw()
    return encode(np.asarray(canvas.buffer_rgba())[h - y1 : h - y0, x0:x1]), x1 - x0


def _grown_box(fig, renderer, tight=None):
    """The box (in) savefig's ``bbox_inches="tight"`` crops ``fig`` to: its tight box
    (measured with ``renderer`` unless given) padded by ``savefig.pad_inches``."""
    import matplotlib

    tight = fig.get_tightbbox(renderer) if tight is None else tight
    return tight.padded(matplotlib.rcParams["savefig.pad_inches"]).frozen()


def _same_crop(box, other, dpi) -> bool:
    """Whether savefig draws the same pixels cropped to ``box`` and to ``other`` (in):
    the same lower left corner (it shifts every artist by it) and the same canvas size
    in whole pixels (the figure's own transform does not depend on the crop's size, and
    its background covers the canvas either way)."""
    size = (int(box.width * dpi), int(box.height * dpi))
    return box.p0.tolist() == other.p0.tolist() and size == (
        int(other.width * dpi),
        int(other.height * dpi),
    )


def _grown_pixels(fig, canvas, box):
    """RGBA pixels of savefig's crop of ``fig`` to ``box`` (in), which may reach past the
    figure: its raw buffer, drawn by the kept renderer of that size."""
    import numpy as np

    buf = io.BytesIO()
    fig.savefig(buf, format="rgba", dpi=fig.dpi, bbox_inches=box)
    width, height = int(canvas.renderer.width), int(canvas.renderer.height)
    return np.frombuffer(buf.getvalue(), np.uint8).reshape(height, width, 4)


def encode(pixels, level=PNG_LEVEL) -> bytes:
    """RGBA ``pixels`` (rows top first, uint8, any row stride) as an 8-bit RGBA PNG.

    Every row gets PNG's "Up" filter (its difference from the row above: a figure's rows
    repeat, so this is mostly zeros) and the whole is deflated at ``level``: about half
    the CPU of PIL's encoder at level 1 (which tries five filters on every row) for about
    the same size. Lossless: the decoded pixels are ``pixels``.
    """
    import numpy as np

    height, width, _ = pixels.shape
    rows = pixels.reshape(height, 4 * width)
    lines = np.empty((height, 4 * width + 1), np.uint8)
    lines[:, 0] = 2  # filter type 2, "Up"
    lines[0, 1:] = rows[0]
    np.subtract(rows[1:], rows[:-1], out=lines[1:, 1:])  # uint8: modulo 256, as PNG wants
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)  # 8 bit RGBA, no interlace
    return b"".join(
        (
            b"\x89PNG\r\n\x1a\n",
            _chunk(b"IHDR", header),
            _chunk(b"IDAT", zlib.compress(lines, level)),
            _chunk(b"IEND", b""),
        )
    )


def _chunk(kind: bytes, data: bytes) -> bytes:
    """One PNG chunk: length, type, data, CRC-32 of type and data."""
    crc = zlib.crc32(kind + data) & 0xFFFFFFFF
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", crc)


def _axes_of(fig):
    """Every Axes of ``fig``, inset (child) axes included."""
    seen, todo = [], list(fig.axes)
    while todo:
        ax = todo.pop()
        if all(ax is not s for s in seen):
            seen.append(ax)
            todo.extend(getattr(ax, "child_axes", ()))
    return seen


def _tick_state(axis):
    """What an axis' ticks follow: its view interval, the axes' place and size on the
    canvas (aspect and layout move them), its scale, locators and formatters."""
    return (
        tuple(float(v) for v in axis.get_view_interval()),
        tuple(axis.axes.bbox.bounds),
        axis.get_scale(),
        *(id(x) for x in (axis.major.locator, axis.major.formatter)),
        *(id(x) for x in (axis.minor.locator, axis.minor.formatter)),
    )


@contextlib.contextmanager
def _ticks_once(fig):
    """Inside: each axis' ``_update_ticks`` answers from its last answer while its
    :func:`_tick_state` holds (the same ticks, positions and labels it would recompute)."""
    axes = [
        a
        for ax in _axes_of(fig)
        for a in getattr(ax, "_axis_map", {}).values()
        if hasattr(type(a), "_update_ticks")
    ]

    def once(axis):
        compute, last = type(axis)._update_ticks.__get__(axis), {}

        def update_ticks():
            state = _tick_state(axis)
            if last.get("state") != state:
                last["ticks"], last["state"] = compute(), state
            return last["ticks"]

        return update_ticks

    for a in axes:
        a._update_ticks = once(a)
    try:
        yield
    finally:
        for a in axes:
            a.__dict__.pop("_update_ticks", None)


def _canvas_class():
    """A FigureCanvasAgg whose renderer (and so matplotlib's text-extent cache) is kept
    between pictures of one size, and whose text shaping is cached (built once)."""
    global _CANVAS
    if _CANVAS is None:
        _CANVAS = _build_canvas_class()
    return _CANVAS


_CANVAS = None


def _build_canvas_class():
    import matplotlib
    from matplotlib.backends.backend_agg import FigureCanvasAgg, RendererAgg, get_hinting_flag

    class Renderer(RendererAgg):
        """RendererAgg with the layout of a plain string cached (its glyphs and their
        offsets depend on the string, the font, its size, the dpi and the hinting)."""

        def draw_text(self, gc, x, y, s, prop, angle, ismath=False, mtext=None):
            if ismath or not hasattr(self, "_draw_text_glyphs_and_boxes"):
                return super().draw_text(gc, x, y, s, prop, angle, ismath, mtext)
            features = mtext.get_fontfeatures() if mtext is not None else None
            language = mtext.get_language() if mtext is not None else None
            flags, rc = get_hinting_flag(), matplotlib.rcParams
            key = (s, prop.copy(), self.dpi, flags, rc["text.hinting_factor"])
            key += (rc["text.kerning_factor"], features and tuple(features), language)
            layouts = _local("layouts", dict)
            items = layouts.get(key)
            if items is None:
                font = self._prepare_font(prop)
                items = list(font._layout(s, flags=flags, features=features, language=language))
                if len(layouts) >= _MAX_LAYOUTS:
                    layouts.clear()
                layouts[key] = items
            size = prop.get_size_in_points()
            glyphs = ((i.ft_object, size, i.glyph_index, 0, 1, i.x, i.y) for i in items)
            self._draw_text_glyphs_and_boxes(gc, x, y, angle, glyphs, [])

        def _get_font_height_metrics(self, prop):
            """(ascent, descent, line gap) of ``prop``'s font at this dpi, px, from its
            OS/2 or hhea table, as matplotlib's ``Text._get_layout`` computes them when a
            renderer does not (this hook is its own), cached: a picture asks for each of
            its texts, several times."""
            key = (prop.copy(), self.dpi)
            kept = _local("heights", dict)
            if key not in kept:
                kept[key] = _font_heights(prop, self.dpi)
            return kept[key]

    class Canvas(FigureCanvasAgg):
        """FigureCanvasAgg drawing with a kept :class:`Renderer` of its size and dpi."""

        def get_renderer(self):
            w, h = self.get_width_height(physical=True)
            key = (w, h, self.figure.dpi)
            kept = _local("renderers", dict)
            if key not in kept:
                if len(kept) >= _MAX_RENDERERS:
                    kept.pop(next(iter(kept)))
                kept[key] = Renderer(w, h, self.figure.dpi)
            self.renderer, self._lastKey = kept[key], key
            return self.renderer

    return Canvas


def _font_heights(prop, dpi):
    """matplotlib's ``Text._get_layout`` font heights: the first of the font's OS/2 and
    hhea tables scaled from font units to pixels (None, None, None: matplotlib measures)."""
    from matplotlib.font_manager import fontManager, get_font

    font = get_font(fontManager._find_fonts_by_props(prop))
    possible = [
        ("OS/2", "sTypoLineGap", "sTypoAscender", "sTypoDescender"),
        ("hhea", "lineGap", "ascent", "descent"),
    ]
    for table_name, linegap_key, ascent_key, descent_key in possible:
        table = font.get_sfnt_table(table_name)
        if table is None:
            continue
        fontsize = prop.get_size_in_points()
        units_per_em = font.get_sfnt_table("head")["unitsPerEm"]
        scale = 1 / units_per_em * fontsize * dpi / 72
        return table[ascent_key] * scale, -table[descent_key] * scale, table[linegap_key] * scale
    return None, None, None


def _local(name, make):
    """This thread's ``name`` (made by ``make()`` the first time)."""
    if not hasattr(_LOCAL, name):
        setattr(_LOCAL, name, make())
    return getattr(_LOCAL, name)
