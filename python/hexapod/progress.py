"""A dependency-free progress bar for the CLI (stderr; redraws in place on a terminal, prints
every 10 % otherwise so that CI logs stay short)."""

from __future__ import annotations

import sys
import time


class ProgressBar:
    def __init__(self, total: int, label: str, stream=None, width: int = 30):
        self.total = max(int(total), 1)
        self.label = label
        self.stream = stream if stream is not None else sys.stderr
        self.width = width
        self.done = 0
        self.start = time.perf_counter()
        self._tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self._last_decile = -1

    def update(self, done: int) -> None:
        self.done = min(int(done), self.total)
        fraction = self.done / self.total
        if self._tty:
            filled = int(self.width * fraction)
            bar = "#" * filled + "-" * (self.width - filled)
            self.stream.write(f"\r{self.label:<28} [{bar}] {100 * fraction:5.1f}% {self._elapsed()}")
            self.stream.flush()
        else:
            decile = int(10 * fraction)
            if decile != self._last_decile:
                self._last_decile = decile
                self.stream.write(f"{self.label}: {100 * fraction:3.0f}% {self._elapsed()}\n")
                self.stream.flush()

    def callback(self):
        """A ``(done, total)`` function for the C++ progress hooks; it adopts their total."""

        def report(done: int, total: int) -> None:
            self.total = max(int(total), 1)
            self.update(done)

        return report

    def advance(self, step: int = 1) -> None:
        self.update(self.done + step)

    def close(self) -> None:
        self.update(self.total)
        if self._tty:
            self.stream.write("\n")
            self.stream.flush()

    def _elapsed(self) -> str:
        return f"{time.perf_counter() - self.start:6.1f}s"

    def __enter__(self):
        self.update(0)
        return self

    def __exit__(self, *exc):
        if exc[0] is None:
            self.close()
        elif self._tty:
            self.stream.write("\n")
        return False
