"""``python -m massprop``: the command line."""

from .cli import main

raise SystemExit(main())
