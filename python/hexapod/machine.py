"""The machine a figure was measured on (for reports and benchmark tables)."""

from __future__ import annotations

import os
import platform
from pathlib import Path


def machine_description() -> dict:
    """CPU model name, core count, OS and Python version."""
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "system": f"{platform.system()} {platform.machine()}",
            "python": platform.python_version()}


def machine_line() -> str:
    m = machine_description()
    return f"{m['cpu']}, {m['cores']} cores, {m['system']}, Python {m['python']}"
