"""Shared pieces of the controller commands (check-move, limits): pose flags in the CLI's units
(lengths in the geometry's unit, roll/pitch/yaw in degrees) and one-line usage errors."""

from __future__ import annotations

import sys

import numpy as np

POSE_METAVAR = ("X", "Y", "Z", "ROLL_DEG", "PITCH_DEG", "YAW_DEG")


def one_line_errors(parser) -> None:
    """Usage errors as one line on stderr, exit status 2 (argparse prints the whole usage)."""

    def error(message: str) -> None:
        print(f"{parser.prog}: error: {message}", file=sys.stderr)
        raise SystemExit(2)

    parser.error = error


def pose_from_flag(values, name: str):
    """(x, y, z, roll, pitch, yaw in degrees) -> 4x4 pose; non-finite values are a usage error."""
    from .. import _core

    x = np.asarray(values, dtype=float)
    if not np.all(np.isfinite(x)):
        raise _core.HexapodError(f"{name}: every value must be finite (got {' '.join(map(str, values))})")
    return _core.pose_from_xyz_rpy(np.concatenate([x[:3], np.radians(x[3:])]))


def add_common(p) -> None:
    from . import _common as c

    c.add_geometry_argument(p)
    c.add_quiet(p)
    p.add_argument("--pivot", nargs=3, type=float, metavar=("PX", "PY", "PZ"),
                   help="centre of rotation in the platform frame (default: its origin, the tool tip)")
    p.add_argument("--min-sigma", type=float, default=0.0,
                   help="least admissible sigma_min of the normalised Jacobian (default 0: off)")
    p.add_argument("--json", action="store_true", help="print the result as JSON")
    one_line_errors(p)
