"""Measured accuracy of hexapod.calibrate on synthetic machines (the tables of docs/calibration.md).

    PYTHONPATH=python python tools/calibration_accuracy.py [OUT]

writes docs/results/calibration/accuracy.md (of this checkout) or OUT (``-``: stdout).

Each case: a nominal geometry, a "real machine" with every free parameter moved by N(0, error^2),
readings at measured poses with N(0, noise^2) added, calibrate(), then the readings of 200 fresh
poses predicted by the calibrated model compared with the real machine's. Seeded: reruns agree.
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

import hexapod as hx


def perturb(model, error, rng, offsets=True, rails=True, joints=True):
    if isinstance(model, hx.StewartPlatform):
        j = error if joints else 0.0
        m = hx.StewartPlatform(model.base_anchors + rng.normal(0, j, (6, 3)),
                               model.platform_anchors + rng.normal(0, j, (6, 3)),
                               min_length=model.min_length, max_length=model.max_length)
    else:
        d = lambda: rng.normal(0, error, (6, 3)) if rails else 0.0  # noqa: E731
        m = hx.GuidewayHexapod(model.guide_start + d(), model.guide_end + d(),
                               model.platform_anchors + rng.normal(0, error, (6, 3)),
                               strut_length=model.strut_length + rng.normal(0, error))
    return m.with_length_offsets(rng.normal(0, error, 6)) if offsets else m


def true_values(result, truth):
    names = hx.calibration_parameter_names(truth)
    if isinstance(truth, hx.StewartPlatform):
        per_leg = [np.concatenate([truth.base_anchors[i], truth.platform_anchors[i], [truth.length_offsets[i]]])
                   for i in range(6)]
        full = np.concatenate(per_leg)
    else:
        per_leg = [np.concatenate([truth.guide_start[i], truth.guide_end[i], truth.platform_anchors[i],
                                   [truth.length_offsets[i]]]) for i in range(6)]
        full = np.concatenate(per_leg + [[truth.strut_length]])
    index = {n: k for k, n in enumerate(names)}
    return np.array([full[index[n]] for n in result.parameter_names])


def case(label, nominal, error, noise, num_poses, seed, free=None, optimal=False, offsets=True, rails=True,
         joints=True):
    rng = np.random.default_rng(seed)
    truth = perturb(nominal, error, rng, offsets, rails, joints)
    candidates = hx.calibration_candidates(nominal, count=500 if optimal else 2 * num_poses, seed=seed)
    # Poses the real machine reaches (a guideway strut may miss its rail near the edge of the area).
    candidates = candidates[np.all(np.isfinite(truth.inverse_kinematics(candidates)), axis=1)]
    candidates = candidates if optimal else candidates[:num_poses]
    poses = candidates[hx.select_calibration_poses(nominal, candidates, num_poses, free).indices] if optimal else candidates
    readings = truth.inverse_kinematics(poses)
    scale = 1.0 if isinstance(nominal, hx.StewartPlatform) else 1.0 / np.mean(nominal.guide_lengths)
    readings = readings + rng.normal(0, noise * scale, readings.shape)
    r = hx.calibrate(nominal, poses, readings, free_parameters=free)
    fresh = hx.calibration_candidates(nominal, count=200, seed=seed + 1)
    fresh = fresh[np.all(np.isfinite(truth.inverse_kinematics(fresh)), axis=1)]
    before = np.sqrt(np.mean((nominal.inverse_kinematics(fresh) - truth.inverse_kinematics(fresh)) ** 2)) / scale
    if not r.solved:
        return f"| {label} | {num_poses} | {noise:g} | {before:.3g} | not solved: {len(r.unidentifiable)} combinations | | | |"
    after = np.sqrt(np.mean((r.model.inverse_kinematics(fresh) - truth.inverse_kinematics(fresh)) ** 2)) / scale
    z = (r.parameters - true_values(r, truth)) / r.std
    return (f"| {label} | {num_poses}{' D-opt' if optimal else ''} | {noise:g} | {before:.3g} | {after:.3g} "
            f"({after / noise:.2f} x noise) | {np.mean(z ** 2):.2f} | {np.max(np.abs(z)):.2f} | "
            f"{np.max(r.std):.3g} |")


DEFAULT_OUT = Path(__file__).resolve().parents[1] / "docs" / "results" / "calibration" / "accuracy.md"


def tables() -> str:
    """Both tables as Markdown."""
    lines = []
    emit = lines.append
    t1, ind, t2 = hx.StewartPlatform.paper_type1(), hx.industrial_hexapod(), hx.GuidewayHexapod.paper_type2()
    big = hx.StewartPlatform.from_parameters(base_radius=800, platform_radius=300, alpha=0.3, beta=0.5,
                                             min_length=700, max_length=1300)
    emit("| machine | poses | noise | prediction RMS before | after | mean z^2 | max abs z | largest std |")
    emit("|---|---|---|---|---|---|---|---|")
    emit(case("type 1 (r1 = 50), errors 0.3, all 42", t1, 0.3, 0.005, 60, 1))
    emit(case("type 1, all 42", t1, 0.3, 0.005, 30, 2))
    emit(case("type 1, all 42", t1, 0.3, 0.005, 30, 2, optimal=True))
    emit(case("type 1, all 42", t1, 0.3, 0.005, 200, 3))
    emit(case("type 1, offsets only (joints exact)", t1, 0.3, 0.005, 10, 4, free=["length_offsets"],
              joints=False))
    emit(case("industrial (~0.5), errors 2e-3, all 42", ind, 2e-3, 1e-5, 60, 5))
    emit(case("1000-size 6-6, errors 2, all 42", big, 2.0, 0.02, 60, 6))
    emit(case("guideway type 2, errors 0.2, rails + joints + l", t2, 0.2, 0.003, 80, 7, offsets=False))
    emit(case("guideway type 2, joints + offsets + l (rails exact)", t2, 0.2, 0.003, 40, 8,
              free=["platform_anchors", "length_offsets", "strut_length"], rails=False))
    emit(case("type 1, all 42, too few poses", t1, 0.3, 0.005, 6, 9))
    emit("")
    emit("How many poses (type 1, all 42, errors 0.3, noise 0.005): random vs D-optimal from 500 candidates")
    emit("")
    emit("| poses | random: prediction RMS after | largest std | D-optimal: prediction RMS after | largest std |")
    emit("|---|---|---|---|---|")
    for n in (8, 10, 15, 20, 30, 60):
        cells = []
        for optimal in (False, True):
            row = case("", t1, 0.3, 0.005, n, 100 + n, optimal=optimal).split("|")
            cells += [row[5].strip(), row[8].strip()] if "not solved" not in row[5] else [row[5].strip(), ""]
        emit(f"| {n} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="tools/calibration_accuracy.py", description=__doc__.split("\n\n")[0])
    p.add_argument("out", nargs="?", default=str(DEFAULT_OUT), help="output file, '-' for stdout (default: %(default)s)")
    args = p.parse_args(argv)
    text = tables()
    if args.out == "-":
        sys.stdout.write(text)
    else:
        from hexapod.files import write_text

        print(write_text(args.out, text))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
