"""Check that the Python environment can run the jumplab notebooks.

Every notebook calls :func:`check_environment` in its first cell.  When all is
well it prints one line without any version numbers, so that the stored output
is the same on every machine (nbval compares it).  When something is wrong it
prints a table of versions and, for each problem, a sentence saying what to do.
"""

from __future__ import annotations

import platform
import re
import sys
from importlib import metadata
from typing import IO

__all__ = ["check_environment", "EnvironmentReport", "PACKAGES"]

#: Distributions the notebooks need, in the order they are reported.
PACKAGES: tuple[str, ...] = (
    "numpy",
    "pandas",
    "matplotlib",
    "ipywidgets",
    "jupyterlab_widgets",
    "pythreejs",
    "jupyterlab",
)

#: Minimum (inclusive) and, where there is one, exclusive maximum version.
#: Keep in step with pyproject.toml.
_REQUIREMENTS: dict[str, tuple[tuple[int, ...], tuple[int, ...] | None]] = {
    "numpy": ((1, 24), None),
    "pandas": ((2, 0), None),
    "matplotlib": ((3, 7), None),
    "ipywidgets": ((8, 1, 1), None),
    "jupyterlab_widgets": ((3, 0, 9), None),
    "pythreejs": ((2, 4, 2), (2, 4, 3)),  # pinned: ==2.4.2
    "jupyterlab": ((4,), (5,)),
}

_SPEC_TEXT = {
    "numpy": "numpy>=1.24",
    "pandas": "pandas>=2.0",
    "matplotlib": "matplotlib>=3.7",
    "ipywidgets": "ipywidgets>=8.1.1",
    "jupyterlab_widgets": "jupyterlab_widgets>=3.0.9",
    "pythreejs": "pythreejs==2.4.2",
    "jupyterlab": "jupyterlab>=4,<5",
}

_MIN_PYTHON = (3, 10)

OK_LINE = "jumplab environment OK: " + ", ".join(PACKAGES) + " present; widget stack supported."


class EnvironmentReport(dict):
    """The result of :func:`check_environment`: ``{package: version or None, 'problems': [...]}``.

    It is a plain ``dict`` everywhere, except that IPython does not echo it as a
    cell result: the printed line (or table) is the report in a notebook, and
    versions must not end up in stored outputs.
    """

    def _ipython_display_(self) -> None:  # pragma: no cover - exercised in notebooks
        return None

    @property
    def ok(self) -> bool:
        return not self["problems"]


def _get_version(dist: str) -> str | None:
    """Installed version of distribution ``dist``, or None when it is not installed."""
    try:
        return metadata.version(dist)
    except metadata.PackageNotFoundError:
        # Some tools spell the distribution with '-' instead of '_'.
        alt = dist.replace("_", "-")
        if alt != dist:
            try:
                return metadata.version(alt)
            except metadata.PackageNotFoundError:
                return None
        return None


def _python_version() -> tuple[int, ...]:
    return tuple(sys.version_info[:3])


def _parse(version: str) -> tuple[int, ...] | None:
    """Release numbers of a version string ('3.0.10rc1' -> (3, 0, 10)); None if unparsable."""
    m = re.match(r"\s*v?(\d+(?:\.\d+)*)", version)
    if not m:
        return None
    return tuple(int(p) for p in m.group(1).split("."))


def _cmp(a: tuple[int, ...], b: tuple[int, ...]) -> int:
    n = max(len(a), len(b))
    a = a + (0,) * (n - len(a))
    b = b + (0,) * (n - len(b))
    return (a > b) - (a < b)


def _dotted(v: tuple[int, ...]) -> str:
    return ".".join(str(p) for p in v)


def _install_hint(spec: str) -> str:
    return f"run: pip install '{spec}' (or `make lab`, which installs everything)"


def _problems_for(versions: dict[str, str | None], py: tuple[int, ...]) -> list[str]:
    problems: list[str] = []
    if _cmp(py, _MIN_PYTHON) < 0:
        problems.append(
            f"Python {_dotted(py)} is too old: jumplab needs Python >= {_dotted(_MIN_PYTHON)}; "
            "create the environment with a newer interpreter, "
            "e.g. `make clean && make lab PYTHON=python3.11`."
        )
    for dist in PACKAGES:
        version = versions.get(dist)
        if version is None:
            problems.append(f"{dist} is not installed; run `make lab` or pip install -e '.[test]'.")
            continue
        parsed = _parse(version)
        if parsed is None:
            problems.append(
                f"{dist} reports an unreadable version {version!r}; "
                f"reinstall it: pip install --force-reinstall '{_SPEC_TEXT[dist]}'."
            )
            continue
        if (
            dist == "jupyterlab_widgets"
            and _cmp(parsed, (3, 0, 6)) >= 0
            and _cmp(parsed, (3, 0, 9)) < 0
        ):
            problems.append(
                f"jupyterlab_widgets {version} is known to break pythreejs 2.4.2 rendering; "
                "run: pip install 'jupyterlab_widgets>=3.0.9'"
            )
            continue
        if dist == "ipywidgets" and _cmp(parsed, (8, 1, 0)) == 0:
            problems.append(
                f"ipywidgets {version} still allows jupyterlab_widgets 3.0.6-3.0.8, which break "
                "pythreejs 2.4.2 rendering; run: pip install 'ipywidgets>=8.1.1' "
                "'jupyterlab_widgets>=3.0.9'"
            )
            continue
        low, high = _REQUIREMENTS[dist]
        if _cmp(parsed, low) < 0 or (high is not None and _cmp(parsed, high) >= 0):
            problems.append(
                f"{dist} {version} is not supported (jumplab needs {_SPEC_TEXT[dist]}); "
                + _install_hint(_SPEC_TEXT[dist])
            )
    return problems


def _table(versions: dict[str, str | None], py: tuple[int, ...]) -> str:
    rows = [("python", _dotted(py), f">={_dotted(_MIN_PYTHON)}")]
    for dist in PACKAGES:
        rows.append((dist, versions.get(dist) or "not installed", _SPEC_TEXT[dist][len(dist) :]))
    w0 = max(len(r[0]) for r in rows + [("package", "", "")])
    w1 = max(len(r[1]) for r in rows + [("", "installed", "")])
    lines = [f"  {'package':<{w0}}  {'installed':<{w1}}  required"]
    lines += [f"  {a:<{w0}}  {b:<{w1}}  {c}" for a, b, c in rows]
    return "\n".join(lines)


def check_environment(verbose: bool = False, file: IO[str] | None = None) -> EnvironmentReport:
    """Check Python and the packages the notebooks need; print a short report.

    Parameters
    ----------
    verbose:
        Print the version table even when everything is fine.
    file:
        Where to print (default: ``sys.stdout``).

    Returns
    -------
    dict
        ``{package: version string or None, ..., 'problems': [sentence, ...]}``.
        It never raises: an unexpected failure is reported as a problem.
    """
    out = file if file is not None else sys.stdout
    report = EnvironmentReport()
    try:
        versions = {dist: _get_version(dist) for dist in PACKAGES}
        py = _python_version()
        report.update(versions)
        report["python"] = _dotted(py)
        problems = _problems_for(versions, py)
        report["problems"] = problems
        if problems:
            n = len(problems)
            print(
                f"jumplab environment: {n} problem{'s' if n != 1 else ''} found "
                f"(on {platform.system() or 'unknown OS'}).",
                file=out,
            )
            print(_table(versions, py), file=out)
            for p in problems:
                print(f"- {p}", file=out)
        elif verbose:
            print(OK_LINE, file=out)
            print(_table(versions, py), file=out)
        else:
            print(OK_LINE, file=out)
    except Exception as exc:  # never raise from the first cell of a notebook
        msg = (
            f"the environment check itself failed ({type(exc).__name__}: {exc}); "
            "run `make lab` to rebuild the environment, or report this as a bug."
        )
        report.setdefault("problems", []).append(msg)
        try:
            print(f"jumplab environment: {msg}", file=out)
        except Exception:
            pass
    return report


def _main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    report = check_environment(verbose="-q" not in argv)
    return 1 if report["problems"] else 0


if __name__ == "__main__":  # python -m jumplab.environment
    raise SystemExit(_main())
