"""Pose interchange with scipy.spatial.transform.Rotation (scipy imported lazily)."""

from __future__ import annotations

import numpy as np

from ._core import HexapodError, pose_from_quaternion, quaternion_from_pose


def pose_from_scipy(translation, rotation) -> np.ndarray:
    """4x4 pose from a translation and a ``scipy.spatial.transform.Rotation``."""
    x, y, z, w = np.asarray(rotation.as_quat(), dtype=float).reshape(4)  # scipy: scalar last
    return pose_from_quaternion(translation, np.array([w, x, y, z]))


def scipy_rotation(pose):
    """The rotation of a 4x4 pose as a ``scipy.spatial.transform.Rotation``."""
    from scipy.spatial.transform import Rotation

    w, x, y, z = quaternion_from_pose(pose)
    return Rotation.from_quat([x, y, z, w])


__all__ = ["pose_from_scipy", "scipy_rotation", "HexapodError"]
