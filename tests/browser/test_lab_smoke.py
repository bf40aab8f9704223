"""Smoke test: the index notebook runs in a real JupyterLab and its widgets render."""

from __future__ import annotations

import pytest

pytestmark = [pytest.mark.browser, pytest.mark.slow]

OK_TEXT = "jumplab environment OK"
RUN_TIMEOUT_MS = 120_000


def test_index_notebook_runs_and_widgets_render(page, lab):
    lab.open_notebook("notebooks/00_index.ipynb")

    # Start from a blank notebook so that stored outputs cannot satisfy the checks.
    lab.run_command("notebook:clear-all-cell-outputs")
    page.wait_for_function(
        "() => !document.querySelector('.jp-Notebook .jp-OutputArea-output')",
        timeout=30_000,
    )
    assert page.locator(".jp-Notebook .jp-OutputArea-output").count() == 0

    lab.run_command("notebook:run-all-cells")

    output = page.locator(".jp-Notebook .jp-OutputArea-output", has_text=OK_TEXT)
    output.first.wait_for(state="attached", timeout=RUN_TIMEOUT_MS)
    output.first.scroll_into_view_if_needed(timeout=10_000)
    assert output.first.is_visible()

    slider = page.locator(".jp-Notebook .widget-slider")
    slider.first.wait_for(state="attached", timeout=RUN_TIMEOUT_MS)
    slider.first.scroll_into_view_if_needed(timeout=10_000)
    slider.first.wait_for(state="visible", timeout=10_000)
    label = page.locator(".jp-Notebook .widget-label", has_text="In the air for 0.5 s")
    label.first.wait_for(state="visible", timeout=30_000)

    # The slider is live: moving it re-runs the callback in the kernel.
    handle = page.locator(".jp-Notebook .widget-slider .noUi-handle").first
    handle.focus()
    page.keyboard.press("ArrowRight")
    page.locator(".jp-Notebook .widget-label", has_text="In the air for 0.6 s").first.wait_for(
        state="visible", timeout=30_000
    )

    assert "Error" not in page.locator(".jp-Notebook .jp-OutputArea").first.inner_text()
    errors = lab.unexpected_js_errors()
    assert not errors, "unexpected JavaScript errors:\n" + "\n".join(errors)
