"""The evaluation records of a run, written as they arrive: ``records.jsonl``, one JSON object per
line, flushed after each, so that an interrupted run loses at most the evaluations in flight and
``resume`` skips every design it has a record of (keyed by the parameter vector's hash).

The run's header (family, measures, settings, task space, ...) is ``run.json`` beside it; a run
resumes only with the same header.
"""
from __future__ import annotations

import json
import math
import threading
from pathlib import Path
from typing import Dict, Iterator, List, Optional

from .._core import HexapodError

__all__ = ["RecordLog", "read_records"]


def read_records(path) -> List[dict]:
    """The records of a log; a last line cut short by an interruption is ignored."""
    path = Path(path)
    if not path.exists():
        return []
    records = []
    lines = path.read_text(encoding="utf-8").splitlines()
    for i, line in enumerate(lines):
        if not line.strip():
            continue
        try:
            records.append(json.loads(line))
        except json.JSONDecodeError:
            if i == len(lines) - 1:
                break  # written when the run was stopped
            raise HexapodError(f"{path}: line {i + 1} is not a JSON record") from None
    return records


class RecordLog:
    """Appends records to ``DIR/records.jsonl`` (thread-safe) and answers finished designs by key.
    ``resume=False`` starts a new log (an existing one is an error unless ``overwrite``)."""

    def __init__(self, directory, header: dict, resume: bool = False, overwrite: bool = False):
        self.directory = Path(directory)
        self.path = self.directory / "records.jsonl"
        self.header_path = self.directory / "run.json"
        self._lock = threading.Lock()
        self._by_key: Dict[str, dict] = {}
        self.directory.mkdir(parents=True, exist_ok=True)
        if resume:
            if not self.header_path.exists():
                raise HexapodError(f"--resume: {self.directory} holds no run to resume (no run.json)")
            old = json.loads(self.header_path.read_text(encoding="utf-8"))
            new = _normal(header)
            differing = sorted(k for k in set(old) | set(new) if old.get(k) != new.get(k))
            if differing:
                raise HexapodError(f"--resume: {self.directory} was run with other settings "
                                   f"(differing: {', '.join(differing)}); use another --out or drop --resume")
            for record in read_records(self.path):
                if record.get("status") in ("ok", "invalid"):  # failed ones are tried again
                    self._by_key[record["key"]] = record
            self._rewrite_clean()
        else:
            if self.path.exists() and not overwrite:
                raise HexapodError(f"{self.path} exists: give --resume to continue that run, or another --out")
            self.header_path.write_text(json.dumps(_normal(header), indent=1), encoding="utf-8")
            self.path.write_text("", encoding="utf-8")
        self._file = open(self.path, "a", encoding="utf-8")
        self.resumed = len(self._by_key)

    def _rewrite_clean(self) -> None:
        # Drop a cut-short last line so that appends start on a fresh line.
        text = self.path.read_text(encoding="utf-8") if self.path.exists() else ""
        if text and not text.endswith("\n"):
            self.path.write_text(text[: text.rfind("\n") + 1], encoding="utf-8")

    def get(self, key: str) -> Optional[dict]:
        with self._lock:
            return self._by_key.get(key)

    def append(self, record: dict) -> None:
        line = json.dumps(record, allow_nan=False, default=_default)
        with self._lock:
            self._file.write(line + "\n")
            self._file.flush()  # survives a killed process; no fsync (a power cut may lose the last lines)
            if record.get("status") in ("ok", "invalid"):
                self._by_key[record["key"]] = record

    def records(self) -> List[dict]:
        return read_records(self.path)

    def __iter__(self) -> Iterator[dict]:
        return iter(self.records())

    def close(self) -> None:
        self._file.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


def _default(value):
    import numpy as np

    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, (np.floating, np.integer)):
        v = value.item()
        return None if isinstance(v, float) and not math.isfinite(v) else v
    raise TypeError(f"not JSON serialisable: {value!r}")


def _normal(header: dict) -> dict:
    """The header as JSON would give it back (tuples as lists), so headers compare equal."""
    return json.loads(json.dumps(header, default=_default))
