"""A one-line progress bar on stderr, shown only when stdout is a terminal (no dependency)."""

from __future__ import annotations

import sys
import time


class Progress:
    def __init__(self, *, enabled: bool, label: str, width: int = 30) -> None:
        self.enabled = enabled
        self.label = label
        self.width = width
        self._last = 0.0
        self._shown = False

    def update(self, fraction_or_count: float, what: str = "") -> None:
        """fraction in [0, 1] (a count above 1 shows as a spinner-less counter)."""
        if not self.enabled:
            return
        now = time.monotonic()
        if now - self._last < 0.05:
            return
        self._last = now
        if fraction_or_count <= 1:
            filled = int(round(self.width * fraction_or_count))
            bar = "#" * filled + "." * (self.width - filled)
            text = f"\r{self.label} [{bar}] {100 * fraction_or_count:3.0f}% {what}"
        else:
            text = f"\r{self.label} {what}"
        sys.stderr.write(text[:120].ljust(100))
        sys.stderr.flush()
        self._shown = True

    def done(self) -> None:
        if self.enabled and self._shown:
            sys.stderr.write("\r" + " " * 100 + "\r")
            sys.stderr.flush()
