"""Issue 20, items 4, 5, 7 and 8: every bad input is an error with a message, of the right type.

Silent answers (NaN max_distance), wrong exception types (RuntimeError for wrong-typed options or
callbacks), misleading messages (out of memory, a geometry out of range) and unbounded sizes."""

import numpy as np
import pytest

import hexapod as hx
from hexapod.evaluation import parse_orientations
from hexapod.studies.tracking import trajectory_poses


@pytest.fixture(scope="module")
def p():
    return hx.StewartPlatform.paper_type1()


@pytest.mark.parametrize("distance, shown", [(float("nan"), "nan"), (-1.0, "-1")])
def test_nearby_assembly_modes_refuses_a_nan_or_negative_max_distance(p, distance, shown):
    q = p.inverse_kinematics(p.home_pose())
    with pytest.raises(hx.HexapodError, match=rf"max_distance must be >= 0 \(infinity = every mode; got {shown}\)"):
        hx.nearby_assembly_modes(p, q, p.home_pose(), max_distance=distance)   # was: [] (silent)
    assert len(hx.nearby_assembly_modes(p, q, p.home_pose(), max_distance=1e-6)) >= 1  # the home pose itself


def test_wrong_typed_options_and_callbacks_are_type_errors_naming_the_argument(p):
    T = p.home_pose()
    q = p.inverse_kinematics(T)
    fk = hx.ForwardKinematics(p)
    with pytest.raises(TypeError, match="options: expected FkOptions or None, got dict"):
        fk.solve(q, T, {"max_iterations": 3})
    with pytest.raises(TypeError, match="options: expected FkOptions or None, got str"):
        fk.solve_batch(q[None], T, options="fast")
    with pytest.raises(TypeError, match="options: expected FkOptions or None, got int"):
        hx.forward_kinematics(p, q, T, options=5)
    g = hx.GuidewayHexapod.paper_type2()
    with pytest.raises(TypeError, match="options: expected FkOptions or None, got int"):
        hx.forward_kinematics(g, g.inverse_kinematics(g.home_pose()), g.home_pose(), options=5)
    with pytest.raises(TypeError, match=r"progress: expected a callable progress\(done, total\) or None, got int"):
        hx.evaluate_workspace(p, hx.WorkspaceOptions(), 5)
    with pytest.raises(TypeError):
        hx.evaluate_workspace(p, 5)


@pytest.mark.parametrize("text, message", [
    ("99999999999999999999", r"a count must lie in \[1, 30001\]"),
    ("3x99999999999999999999", r"AZIMUTHS in \[1, 10000\]"),
    ("2000x4", r"RINGS must lie in \[0, 1000\]"),
    ("9" * 5000, r"got '9999999999.*\.\.\.'\)"),     # the message does not repeat the whole value
])
def test_orientation_counts_beyond_the_limits_are_a_message_not_a_traceback(text, message):
    with pytest.raises(hx.HexapodError, match=message) as caught:
        parse_orientations(text)
    assert len(str(caught.value)) < 200


def test_cli_orientations_out_of_range_exits_2(capsys):
    from hexapod.cli import main
    assert main(["evaluate", "paper-type1", "--orientations", "99999999999999999999"]) == 2
    assert "--orientations: a count must lie in" in capsys.readouterr().err


def test_out_of_memory_while_converting_is_a_memory_error_not_a_type_complaint(p):
    class Huge:                 # what numpy does when the float64 copy cannot be allocated
        def __array__(self, dtype=None, copy=None):
            raise MemoryError

    with pytest.raises(MemoryError, match="poses: out of memory while converting the input to a float64 array"):
        p.inverse_kinematics(Huge())

    class Interrupted:
        def __array__(self, dtype=None, copy=None):
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):       # kept, not turned into "expected an array of numbers"
        p.inverse_kinematics(Interrupted())
    with pytest.raises(hx.HexapodError, match="poses: expected an array of numbers, got str"):
        p.inverse_kinematics("abc")


@pytest.mark.parametrize("scale", [1e-200, 1e-182])
def test_a_geometry_below_the_smallest_size_is_out_of_range_not_coincident(p, scale):
    with pytest.raises(hx.HexapodError, match=r"base_anchors: the anchors lie within .* of their centroid, below the "
                                              r"smallest accepted geometry size 1e-180 \(out of range"):
        hx.StewartPlatform(p.base_anchors * scale, p.platform_anchors * scale, 0.0, 200 * scale)


@pytest.mark.parametrize("scale", [1e-175, 1e-160])
def test_a_tiny_geometry_above_the_limit_is_solved_exactly(p, scale):
    tiny = hx.StewartPlatform(p.base_anchors * scale, p.platform_anchors * scale, 0.0, 200 * scale)
    T = p.home_pose()
    T_tiny = T.copy()
    T_tiny[:3, 3] *= scale
    assert np.allclose(tiny.inverse_kinematics(T_tiny) / scale, p.inverse_kinematics(T), rtol=1e-12)


def test_trajectory_samples_are_capped():
    with pytest.raises(hx.HexapodError, match=r"gives 1e\+08 samples, more than the largest accepted 10000000"):
        hx.sample_paper_trajectory("A", 1e-3, 1e5 - 1e-3)          # was accepted: ~22 GB
    with pytest.raises(hx.HexapodError, match=r"more than the largest accepted 10000000"):
        trajectory_poses(lambda t: np.eye(4), 1e-9, 1.0)
    with pytest.raises(hx.HexapodError, match="period must be finite and > 0"):
        trajectory_poses(lambda t: np.eye(4), float("nan"), 1.0)
    assert hx.sample_paper_trajectory("A", 1e-3, 0.01).shape == (11, 4, 4)


OOM_CHILD = r"""
import resource
import numpy as np
import hexapod as hx
p = hx.StewartPlatform.paper_type1()
poses = np.zeros((2**22, 4, 4), np.float32)          # 256 MiB; its float64 copy needs 512 MiB
with open("/proc/self/status") as f:
    size = next(int(line.split()[1]) * 1024 for line in f if line.startswith("VmSize"))
resource.setrlimit(resource.RLIMIT_AS, (size + 128 * 2**20, resource.RLIM_INFINITY))
try:
    p.inverse_kinematics(poses)
except MemoryError as error:
    print(error)
"""


@pytest.mark.skipif(__import__("os").environ.get("HEXAPOD_SANITIZED") == "1",
                    reason="AddressSanitizer reserves terabytes of shadow memory: no address-space limit")
def test_a_real_out_of_memory_during_conversion_says_so():
    import os
    import subprocess
    import sys
    done = subprocess.run([sys.executable, "-c", OOM_CHILD], capture_output=True, text=True, timeout=60,
                          env=dict(os.environ, PYTHONPATH=os.pathsep.join(sys.path)))
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "poses: out of memory while converting the input to a float64 array of 67108864 numbers"
