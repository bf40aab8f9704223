"""Command line: ``python -m jumplab reproduce --out DIR`` (see :mod:`jumplab.reproduce`)."""

from __future__ import annotations

import argparse
import sys


def main(argv=None):
    p = argparse.ArgumentParser(prog="python -m jumplab", description="jumplab command line")
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("reproduce", help="write every reproduced table and figure")
    r.add_argument("--out", default="build/reproduce", help="output folder")
    r.add_argument("--no-figures", action="store_true", help="tables only")
    a = p.parse_args(argv)
    if a.command == "reproduce":
        from .reproduce import reproduce

        for path in reproduce(a.out, figures=not a.no_figures):
            print(path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
