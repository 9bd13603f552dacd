"""Pose helpers for one pose or a batch, interchange with scipy, and poses read from files.

Every helper takes one pose and gives one answer, or takes a batch (a leading axis of N) and gives a
batch, as numpy and scipy do: ``pose_from_rpy(t, rpy)`` with (3,) inputs is a (4, 4) pose, with
(N, 3) inputs (or one of them (3,), broadcast) an (N, 4, 4) stack. The per-pose work is the C++
function of the same name (``hexapod._core``); scipy is imported lazily.

Rotations read from files with few decimals are not rotations to 1e-6 (the rigidity check of every
pose argument). ``nearest_rotation`` projects onto SO(3); ``orthonormalize_poses`` and
``load_poses(..., orthonormalize=True)`` do it for whole poses, refusing matrices that are far
from any rotation.
"""

from __future__ import annotations

from pathlib import Path
from typing import Tuple, Union

import numpy as np

from . import _core
from ._core import HexapodError, nearest_rotation, rotation_defect

#: Pose arguments must be rigid to this tolerance (the C++ check).
RIGIDITY_TOLERANCE = 1e-6
#: orthonormalize refuses a rotation block with a larger defect: that is not rounding.
ORTHONORMALIZE_LIMIT = 1e-2


def _array(value, name: str) -> np.ndarray:
    """``value`` as a float array; anything else is the C++ layer's error."""
    try:
        return np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise HexapodError(f"{name}: expected an array of numbers, got {type(value).__name__}") from None


def _rows(value, width: int, name: str) -> Tuple[np.ndarray, bool]:
    a = _array(value, name)
    if a.shape == (width,):
        return a[None, :], True
    if a.ndim == 2 and a.shape[1] == width:
        return a, False
    raise HexapodError(f"{name}: expected shape ({width},) or (N, {width}); got {a.shape}")


def _poses(value, name: str = "pose") -> Tuple[np.ndarray, bool]:
    a = _array(value, name)
    if a.shape == (4, 4):
        return a[None], True
    if a.ndim == 3 and a.shape[1:] == (4, 4):
        return a, False
    raise HexapodError(f"{name}: expected shape (4, 4) or (N, 4, 4); got {a.shape}")


def _broadcast(a: np.ndarray, b: np.ndarray, names: str) -> Tuple[np.ndarray, np.ndarray]:
    if len(a) == len(b):
        return a, b
    if len(a) == 1:
        return np.broadcast_to(a, (len(b), a.shape[1])), b
    if len(b) == 1:
        return a, np.broadcast_to(b, (len(a), b.shape[1]))
    raise HexapodError(f"{names}: batch sizes differ ({len(a)} and {len(b)})")


def _stack(items, single: bool, shape: Tuple[int, ...]) -> np.ndarray:
    out = np.stack(items) if items else np.zeros((0, *shape))
    return out[0] if single else out


def pose_from_rpy(translation, rpy) -> np.ndarray:
    """4x4 pose(s) from translation(s) and roll-pitch-yaw angles (radians): R = Rz(yaw) Ry(pitch) Rx(roll).
    (3,) and (3,) give (4, 4); (N, 3) with (N, 3) or (3,) give (N, 4, 4)."""
    t, r = _array(translation, "translation"), _array(rpy, "rpy")
    if t.shape == (3,) and r.shape == (3,):  # one pose: straight to C++
        return _core.pose_from_rpy(t, r)
    t, t_single = _rows(t, 3, "translation")
    r, r_single = _rows(r, 3, "rpy")
    t, r = _broadcast(t, r, "translation, rpy")
    return _stack([_core.pose_from_rpy(a, b) for a, b in zip(t, r)], t_single and r_single, (4, 4))


def pose_from_xyz_rpy(xyz_rpy) -> np.ndarray:
    """4x4 pose from (x, y, z, roll, pitch, yaw) (radians), or (N, 4, 4) from (N, 6) rows."""
    x = _array(xyz_rpy, "xyz_rpy")
    if x.shape == (6,):
        return _core.pose_from_xyz_rpy(x)
    x, single = _rows(x, 6, "xyz_rpy")
    return _stack([_core.pose_from_xyz_rpy(row) for row in x], single, (4, 4))


def rpy_from_pose(pose) -> Tuple[np.ndarray, np.ndarray]:
    """(translation, rpy) of a 4x4 pose, or ((N, 3), (N, 3)) of an (N, 4, 4) stack."""
    T = _array(pose, "pose")
    if T.shape == (4, 4):
        return _core.rpy_from_pose(T)
    T, single = _poses(T)
    pairs = [_core.rpy_from_pose(p) for p in T]
    t = _stack([p[0] for p in pairs], single, (3,))
    r = _stack([p[1] for p in pairs], single, (3,))
    return t, r


def pose_from_scipy(translation, rotation) -> np.ndarray:
    """4x4 pose from a translation and a ``scipy.spatial.transform.Rotation``; a batch Rotation of
    N rotations (with (N, 3) or one (3,) translation) gives (N, 4, 4)."""
    quat = np.asarray(rotation.as_quat(), dtype=float)  # scipy: (x, y, z, w), scalar last
    single_rotation = quat.ndim == 1
    q = quat.reshape(-1, 4)[:, [3, 0, 1, 2]]
    t, t_single = _rows(translation, 3, "translation")
    if single_rotation and not t_single:
        raise HexapodError(f"translation: one rotation takes one (3,) translation; got {np.shape(translation)}")
    t, q = _broadcast(t, q, "translation, rotation")
    return _stack([_core.pose_from_quaternion(a, b) for a, b in zip(t, q)], single_rotation, (4, 4))


def scipy_rotation(pose):
    """The rotation of a 4x4 pose as a ``scipy.spatial.transform.Rotation``, or of an (N, 4, 4)
    stack as one batch Rotation."""
    from scipy.spatial.transform import Rotation

    T, single = _poses(pose)
    wxyz = np.array([_core.quaternion_from_pose(p) for p in T]).reshape(-1, 4)
    xyzw = wxyz[:, [1, 2, 3, 0]]
    return Rotation.from_quat(xyzw[0] if single else xyzw)


def orthonormalize_poses(pose, limit: float = ORTHONORMALIZE_LIMIT) -> np.ndarray:
    """Pose(s) with each rotation block replaced by its nearest rotation and the last row set to
    (0, 0, 0, 1). A rotation block whose defect exceeds ``limit`` (not rounding, a wrong matrix)
    raises HexapodError naming the pose."""
    T, single = _poses(pose)
    if not np.isfinite(T).all():
        bad = int(np.nonzero(~np.isfinite(T).reshape(len(T), -1).all(axis=1))[0][0])
        raise HexapodError(f"pose {bad}: must be finite")
    out = T.copy()
    if len(T):
        defects = np.atleast_1d(rotation_defect(T[:, :3, :3]))
        bad = np.nonzero(defects > limit)[0]
        if bad.size:
            k = int(bad[0])
            raise HexapodError(f"pose {k}: rotation block is not a rotation (defect {defects[k]:.3g} > {limit:g}); "
                               "orthonormalize corrects rounding only")
        out[:, :3, :3] = nearest_rotation(T[:, :3, :3])
        out[:, 3, :] = (0.0, 0.0, 0.0, 1.0)
    return out[0] if single else out


def load_poses(path: Union[str, Path], orthonormalize: bool = False) -> np.ndarray:
    """(N, 4, 4) poses from a file: ``.npy`` of shape (N, 4, 4), or text (``.csv``, comma or
    whitespace separated, ``#`` comments) with 16 values per row (each 4x4 pose row-major) or 12
    (its top three rows). Without ``orthonormalize`` every pose must be rigid to 1e-6 (the error
    names the first pose that is not); with it, rotations are projected (``orthonormalize_poses``)."""
    path = Path(path)
    if path.suffix == ".npy":
        try:
            poses = np.load(path, allow_pickle=False)
        except ValueError as error:
            raise HexapodError(f"{path}: not a .npy array file ({error})") from None
        poses = np.asarray(poses, dtype=float)
        if poses.ndim != 3 or poses.shape[1:] != (4, 4):
            raise HexapodError(f"{path}: expected an (N, 4, 4) array of poses, got shape {poses.shape}")
    else:
        text = path.read_text(encoding="utf-8")
        rows = []
        for number, line in enumerate(text.splitlines(), 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            try:
                values = [float(v) for v in line.replace(",", " ").split()]
            except ValueError:
                if not rows:  # a header line
                    continue
                raise HexapodError(f"{path}:{number}: not a row of numbers") from None
            if len(values) not in (12, 16):
                raise HexapodError(f"{path}:{number}: expected 16 values (a 4x4 pose, row-major) or 12 "
                                   f"(its top three rows); got {len(values)}")
            if len(values) == 12:
                values += [0.0, 0.0, 0.0, 1.0]
            rows.append(values)
        poses = np.array(rows, dtype=float).reshape(-1, 4, 4)
    if orthonormalize:
        try:
            return orthonormalize_poses(poses)
        except HexapodError as error:
            raise HexapodError(f"{path}: {error}") from None
    _check_rigid(poses, path)
    return poses


def _check_rigid(poses: np.ndarray, path: Path) -> None:
    if not len(poses):
        return
    finite = np.isfinite(poses).reshape(len(poses), -1).all(axis=1)
    defects = np.full(len(poses), np.inf)
    if finite.any():
        defects[finite] = np.atleast_1d(rotation_defect(poses[finite, :3, :3]))
    last_row = np.abs(poses[:, 3, :] - (0.0, 0.0, 0.0, 1.0)).max(axis=1)
    bad = np.nonzero((defects > RIGIDITY_TOLERANCE) | ~(last_row <= RIGIDITY_TOLERANCE))[0]
    if bad.size:
        k = int(bad[0])
        raise HexapodError(f"{path}: pose {k} is not rigid to {RIGIDITY_TOLERANCE:g} (rotation defect "
                           f"{defects[k]:.3g}); rounded rotations can be projected with orthonormalize=True "
                           "(CLI: --orthonormalize)")


__all__ = ["pose_from_rpy", "pose_from_xyz_rpy", "rpy_from_pose", "pose_from_scipy", "scipy_rotation",
           "nearest_rotation", "rotation_defect", "orthonormalize_poses", "load_poses", "HexapodError"]
