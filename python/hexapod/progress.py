"""The one progress bar of the package (stderr): elapsed time and an estimate of the time left.

On a terminal it redraws in place; otherwise it prints a line every 10 % so that CI logs stay short.
``enabled=False`` (``--quiet``) makes every call a no-op. Use it as a context manager::

    with ProgressBar(len(jobs), "fk-study", enabled=not args.quiet) as bar:
        for job in jobs:
            run(job)
            bar.advance()

or hand ``bar.callback()`` to a C++ hook that reports ``(done, total)`` (``evaluate_workspace``).
"""

from __future__ import annotations

import sys
import time
from typing import Callable, Optional


def format_duration(seconds: float) -> str:
    """``7.3s``, ``2m05s``, ``1h02m``."""
    if not seconds >= 0 or seconds == float("inf"):
        return "?"
    if seconds < 60:
        return f"{seconds:.1f}s"
    minutes, secs = divmod(int(round(seconds)), 60)
    if minutes < 60:
        return f"{minutes}m{secs:02d}s"
    hours, minutes = divmod(minutes, 60)
    return f"{hours}h{minutes:02d}m"


class ProgressBar:
    def __init__(self, total: int, label: str, stream=None, width: int = 30, enabled: bool = True,
                 clock: Callable[[], float] = time.perf_counter):
        self.total = max(int(total), 1)
        self.label = label
        self.stream = stream if stream is not None else sys.stderr
        self.width = width
        self.enabled = enabled
        self.done = 0
        self._clock = clock
        self.start = clock()
        self._tty = hasattr(self.stream, "isatty") and self.stream.isatty()
        self._last_decile = -1
        self._closed = False

    def update(self, done: int) -> None:
        self.done = min(max(int(done), 0), self.total)
        if not self.enabled or self._closed:
            return
        fraction = self.done / self.total
        if self._tty:
            filled = int(self.width * fraction)
            bar = "#" * filled + "-" * (self.width - filled)
            self.stream.write(f"\r{self.label:<28} [{bar}] {100 * fraction:5.1f}% {self.timing()}\033[K")
            self.stream.flush()
        else:
            decile = int(10 * fraction)
            if decile != self._last_decile:
                self._last_decile = decile
                self.stream.write(f"{self.label}: {100 * fraction:3.0f}% {self.timing()}\n")
                self.stream.flush()

    def callback(self) -> Callable[[int, int], None]:
        """A ``(done, total)`` function for the C++ progress hooks; it adopts their total."""

        def report(done: int, total: int) -> None:
            if total > 0:
                self.total = max(int(total), 1)
            self.update(done)

        return report

    def advance(self, step: int = 1) -> None:
        self.update(self.done + step)

    def close(self) -> None:
        if self._closed:
            return
        self.update(self.total)
        self._closed = True
        if self.enabled and self._tty:
            self.stream.write("\n")
            self.stream.flush()

    def elapsed(self) -> float:
        return self._clock() - self.start

    def remaining(self) -> Optional[float]:
        """Seconds left at the mean rate so far (None before the first step)."""
        if self.done <= 0:
            return None
        return self.elapsed() * (self.total - self.done) / self.done

    def timing(self) -> str:
        """``12.0s elapsed, ~30.5s left`` (the estimate once a step is done)."""
        left = self.remaining()
        text = f"{format_duration(self.elapsed())} elapsed"
        if left is not None and self.done < self.total:
            text += f", ~{format_duration(left)} left"
        return text

    def __enter__(self):
        self.update(0)
        return self

    def __exit__(self, *exc):
        if exc[0] is None:
            self.close()
        else:
            self._closed = True
            if self.enabled and self._tty:
                self.stream.write("\n")
        return False

