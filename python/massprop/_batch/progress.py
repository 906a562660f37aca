"""Progress of a batch run on stderr: a live line on a terminal, periodic plain lines
otherwise, and a closing summary by status."""

from __future__ import annotations

import sys
import time
from collections import Counter
from typing import Optional, TextIO

from . import STATUSES


class Progress:
    """Counts records by status and reports as they come (``live``), and at the end."""

    def __init__(
        self,
        total: int,
        stream: Optional[TextIO] = None,
        every: float = 5.0,
        live: bool = True,
    ) -> None:
        self.total = total
        self.live = live
        self.stream = stream if stream is not None else sys.stderr
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.every = 0.1 if self.tty else every
        self.start = time.monotonic()
        self.last = 0.0
        self.counts: Counter[str] = Counter()

    def _line(self) -> str:
        done = sum(self.counts.values())
        elapsed = max(time.monotonic() - self.start, 1e-9)
        rate = done / elapsed
        bad = self.counts["error"] + self.counts["timeout"]
        eta = (self.total - done) / rate if rate > 0 else float("inf")
        eta_text = f"{eta:.0f} s" if eta != float("inf") else "?"
        return f"{done}/{self.total} files  {rate:.1f} files/s  {bad} errors so far  ETA {eta_text}"

    def update(self, status: str) -> None:
        self.counts[status] += 1
        if not self.live:
            return
        now = time.monotonic()
        if now - self.last < self.every and sum(self.counts.values()) < self.total:
            return
        self.last = now
        if self.tty:
            self.stream.write("\r" + self._line() + "\x1b[K")
        else:
            self.stream.write("massprop: " + self._line() + "\n")
        self.stream.flush()

    def summary(self) -> str:
        done = sum(self.counts.values())
        parts = ", ".join(f"{self.counts[s]} {s}" for s in STATUSES if self.counts[s])
        took = time.monotonic() - self.start
        return f"{done} files in {took:.1f} s: {parts or 'nothing to do'}"

    def close(self) -> None:
        if self.tty and self.live:
            self.stream.write("\n")
        self.stream.write("massprop: " + self.summary() + "\n")
        self.stream.flush()
