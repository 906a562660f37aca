"""``massprop examples``: copies the example files shipped with the package (the README's
quickstart runs on them) into a folder."""

from __future__ import annotations

import argparse
import sys
from typing import Any

from .._examples import copy_examples


def add(sub: Any) -> None:
    sp = sub.add_parser(
        "examples",
        help="copy the example meshes and robot the README's quickstart uses into a folder",
    )
    sp.add_argument(
        "folder",
        metavar="DIR",
        nargs="?",
        default="massprop-examples",
        help="where to copy them (made if missing; default: massprop-examples)",
    )
    sp.set_defaults(run=run, body=False)


def run(args: argparse.Namespace) -> int:
    try:
        written = copy_examples(args.folder)
    except OSError as err:
        print(f"massprop: error: {err}", file=sys.stderr)
        return 1
    for path in written:
        print(path.as_posix())
    return 0
