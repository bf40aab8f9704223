"""Shared fixtures for browser tests: a throwaway JupyterLab server and a Chromium page.

- ``lab_server`` (session): starts ``jupyter lab`` on a free localhost port with no token,
  config/data/runtime/workspace/settings dirs in a temp dir (the user's Jupyter config is
  never read or written), waits (bounded) for ``/api/status`` and yields the base URL.
- ``browser`` (session): headless system Chromium (``/usr/bin/chromium``) through the
  Playwright sync API. No browser is ever downloaded.
- ``page`` (function): a fresh page; console errors and page errors are collected in
  ``page.js_errors`` and a screenshot is saved under ``tests/browser/screenshots/``.
- ``lab`` (function): helpers bound to ``page`` and ``lab_server``: ``lab.open_notebook(path)``,
  ``lab.run_command(command_id)``, ``lab.unexpected_js_errors()``.

Everything is torn down in ``finally`` blocks, and every wait has a timeout.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from collections.abc import Iterator
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SCREENSHOTS = Path(__file__).resolve().parent / "screenshots"
#: Notebooks that browser tests generate at test time live here (under the served root,
#: git-ignored by a ``.gitignore`` of ``*`` written with them, never collected by nbval).
WORK_DIR = Path(__file__).resolve().parent / "_work"
collect_ignore_glob = ["_work/*"]
CHROMIUM = Path("/usr/bin/chromium")
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
]
SERVER_START_TIMEOUT_S = 60
NAV_TIMEOUT_MS = 60_000

# Console/page error texts that are known to be harmless in a headless, offline Lab.
# Keep this list short and specific: a 404 for a labextension bundle, for example, is a
# real failure (widgets would not render). On JupyterLab 4.6 the index notebook logs no
# console errors at all, so nothing is allowed yet; add exact substrings with a reason.
KNOWN_HARMLESS_JS_ERRORS: tuple[str, ...] = ()


def _is_harmless(text: str) -> bool:
    return any(known in text for known in KNOWN_HARMLESS_JS_ERRORS)


def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _require_chromium() -> None:
    if CHROMIUM.exists():
        return
    msg = (
        f"{CHROMIUM} is missing: browser tests use Debian's chromium "
        "(apt-get install chromium); .ci/run installs it. No browser is downloaded."
    )
    if os.environ.get("CI", "").lower() in {"1", "true", "yes"}:
        pytest.fail(msg, pytrace=False)
    pytest.skip(msg)


def _wait_for_status(url: str, proc: subprocess.Popen, log: Path, timeout: float) -> None:
    deadline = time.monotonic() + timeout
    last_error = "no answer yet"
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            raise RuntimeError(
                f"jupyter lab exited early with code {proc.returncode}:\n{log.read_text()[-4000:]}"
            )
        try:
            with urllib.request.urlopen(url + "api/status", timeout=2) as resp:
                if resp.status == 200:
                    json.loads(resp.read().decode())
                    return
        except (urllib.error.URLError, OSError, ValueError) as exc:
            last_error = repr(exc)
        time.sleep(0.25)
    raise TimeoutError(
        f"jupyter lab did not answer {url}api/status within {timeout:.0f} s ({last_error}):\n"
        f"{log.read_text()[-4000:]}"
    )


def _stop(proc: subprocess.Popen) -> None:
    if proc.poll() is not None:
        return
    try:
        os.killpg(proc.pid, signal.SIGTERM)
    except ProcessLookupError:
        return
    try:
        proc.wait(timeout=15)
    except subprocess.TimeoutExpired:
        try:
            os.killpg(proc.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        proc.wait(timeout=10)


# User-settings overrides for the private server: render every cell (no windowing, so
# off-screen outputs are in the DOM), and no news/update pop-ups.
LAB_SETTINGS = {
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
    # Tests change notebooks in the browser (run cells, move sliders): never save them.
    "@jupyterlab/docmanager-extension/plugin.jupyterlab-settings": {"autosave": False},
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "fetchNews": "false",
        "checkForUpdates": False,
    },
}


def _write_lab_settings(settings_dir: Path) -> None:
    for rel, value in LAB_SETTINGS.items():
        path = settings_dir / rel
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(value))


@pytest.fixture(scope="session")
def lab_server() -> Iterator[str]:
    """Start a private JupyterLab rooted at the repository; yield its base URL."""
    _require_chromium()
    tmp = Path(tempfile.mkdtemp(prefix="jumplab-lab-"))
    port = _free_port()
    env = dict(os.environ)
    for var, sub in {
        "JUPYTER_CONFIG_DIR": "config",
        "JUPYTER_DATA_DIR": "data",
        "JUPYTER_RUNTIME_DIR": "runtime",
        "IPYTHONDIR": "ipython",
        "JUPYTERLAB_SETTINGS_DIR": "settings",
        "JUPYTERLAB_WORKSPACES_DIR": "workspaces",
        "MPLCONFIGDIR": "mpl",
    }.items():
        (tmp / sub).mkdir()
        env[var] = str(tmp / sub)
    _write_lab_settings(tmp / "settings")
    env.pop("JUPYTER_PATH", None)
    env.pop("JUPYTER_CONFIG_PATH", None)
    env.pop("JUPYTER_TOKEN", None)
    # Widgets must come from this environment, not from the user's site.
    env["PYTHONNOUSERSITE"] = "1"
    # The kernel must import the package under test from this checkout.
    env["PYTHONPATH"] = os.pathsep.join(
        [str(REPO)] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else [])
    )
    cmd = [
        sys.executable,
        "-m",
        "jupyterlab",
        "--no-browser",
        "--ServerApp.token=",
        "--ServerApp.password=",
        "--ServerApp.ip=127.0.0.1",
        f"--port={port}",
        "--ServerApp.port_retries=0",
        f"--ServerApp.root_dir={REPO}",
        f"--LabApp.workspaces_dir={tmp / 'workspaces'}",
        f"--LabApp.user_settings_dir={tmp / 'settings'}",
        "--LabApp.news_url=",
        "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
        "--LabApp.expose_app_in_browser=True",
        "--ServerApp.open_browser=False",
    ]
    if hasattr(os, "geteuid") and os.geteuid() == 0:  # CI runs as root
        cmd.append("--allow-root")
    log = tmp / "jupyter-lab.log"
    base_url = f"http://127.0.0.1:{port}/"
    with log.open("w") as log_fh:
        proc = subprocess.Popen(
            cmd,
            cwd=REPO,
            env=env,
            stdin=subprocess.DEVNULL,
            stdout=log_fh,
            stderr=subprocess.STDOUT,
            start_new_session=True,
        )
        try:
            _wait_for_status(base_url, proc, log, SERVER_START_TIMEOUT_S)
            yield base_url
        finally:
            _stop(proc)
            shutil.rmtree(tmp, ignore_errors=True)


@pytest.fixture(scope="session")
def browser(lab_server: str):
    """Headless system Chromium via Playwright (never downloads a browser)."""
    _require_chromium()
    from playwright.sync_api import sync_playwright

    pw = sync_playwright().start()
    try:
        chromium = pw.chromium.launch(
            executable_path=str(CHROMIUM),
            headless=True,
            args=CHROMIUM_ARGS,
            timeout=NAV_TIMEOUT_MS,
        )
        try:
            yield chromium
        finally:
            chromium.close()
    finally:
        pw.stop()


@pytest.fixture
def page(browser, request):
    """A fresh page that records JS errors in ``page.js_errors``; screenshots on teardown."""
    context = browser.new_context(viewport={"width": 1400, "height": 1000})
    context.set_default_timeout(NAV_TIMEOUT_MS)
    pg = context.new_page()
    errors: list[str] = []

    def on_console(msg):
        if msg.type == "error":
            errors.append(f"console.error: {msg.text}")

    pg.on("console", on_console)
    pg.on("pageerror", lambda exc: errors.append(f"pageerror: {exc}"))
    pg.js_errors = errors  # type: ignore[attr-defined]
    try:
        yield pg
    finally:
        try:
            SCREENSHOTS.mkdir(parents=True, exist_ok=True)
            name = re.sub(r"[^A-Za-z0-9_.-]+", "_", request.node.name)
            pg.screenshot(path=str(SCREENSHOTS / f"{name}.png"), full_page=True, timeout=15_000)
        except Exception as exc:  # a failed screenshot must not hide the real failure
            print(f"screenshot failed: {exc!r}")
        finally:
            context.close()


def unexpected_js_errors(page) -> list[str]:
    """The collected console/page errors that are not in KNOWN_HARMLESS_JS_ERRORS."""
    return [e for e in page.js_errors if not _is_harmless(e)]


def run_command(page, command_id: str, args: dict | None = None, timeout_ms: int = 30_000):
    """Run a JupyterLab command through ``window.jupyterapp`` (exposed by the fixture)."""
    page.wait_for_function("() => !!window.jupyterapp", timeout=timeout_ms)
    return page.evaluate(
        "([id, args]) => window.jupyterapp.commands.execute(id, args)",
        [command_id, args or {}],
    )


def open_notebook(page, base_url: str, path: str, workspace: str = "smoke") -> None:
    """Open ``path`` (relative to the repo) in a fresh workspace and wait for its kernel."""
    page.goto(
        f"{base_url}lab/workspaces/{workspace}/tree/{path}?reset",
        wait_until="domcontentloaded",
        timeout=NAV_TIMEOUT_MS,
    )
    page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=NAV_TIMEOUT_MS)
    dismiss_kernel_dialog(page)
    # Wait (bounded) until the kernel reports idle in the notebook toolbar/status.
    page.wait_for_function(
        """() => {
            const app = window.jupyterapp;
            if (!app) return false;
            const w = app.shell.currentWidget;
            const ctx = w && w.sessionContext;
            return !!(ctx && ctx.session && ctx.session.kernel &&
                      ctx.session.kernel.status === 'idle');
        }""",
        timeout=NAV_TIMEOUT_MS,
    )


def dismiss_kernel_dialog(page, timeout_ms: int = 5_000) -> None:
    """Accept the kernel-selection dialog if JupyterLab shows one."""
    dialog = page.locator(".jp-Dialog")
    try:
        dialog.wait_for(state="visible", timeout=timeout_ms)
    except Exception:
        return
    select = dialog.get_by_role("button", name=re.compile(r"^(Select|Select Kernel)$"))
    if select.count():
        select.first.click()
    else:
        page.keyboard.press("Enter")
    dialog.wait_for(state="hidden", timeout=timeout_ms * 2)


@pytest.fixture
def work_dir() -> Iterator[Path]:
    """:data:`WORK_DIR`, with a ``.gitignore`` of ``*``; notebooks written there by the test
    (and their checkpoints) are deleted afterwards, even on failure."""
    WORK_DIR.mkdir(exist_ok=True)
    (WORK_DIR / ".gitignore").write_text("*\n")
    try:
        yield WORK_DIR
    finally:
        for nb in WORK_DIR.glob("*.ipynb"):
            nb.unlink(missing_ok=True)
        shutil.rmtree(WORK_DIR / ".ipynb_checkpoints", ignore_errors=True)


class Lab:
    """Helpers for one page talking to the session's JupyterLab server."""

    def __init__(self, page, base_url: str):
        self.page = page
        self.base_url = base_url

    def open_notebook(self, path: str, workspace: str = "smoke") -> None:
        open_notebook(self.page, self.base_url, path, workspace)

    def run_command(self, command_id: str, args: dict | None = None):
        return run_command(self.page, command_id, args)

    def unexpected_js_errors(self) -> list[str]:
        return unexpected_js_errors(self.page)


@pytest.fixture
def lab(page, lab_server) -> Lab:
    return Lab(page, lab_server)
