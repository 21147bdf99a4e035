"""The Python package against independent figures: the analytic linear and circular
paths, h_m and its inverse, the plan's own verify and a tampered copy, determinism."""

import csv
import io
import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import fold_plan

ROOT = Path(__file__).resolve().parents[2]
ROBOT = ROOT / "robots" / "clopema.urdf"


@pytest.fixture(scope="module")
def plan():
    return fold_plan.plan_fold(robot=ROBOT, x_f=0.4, seed=1)


def test_a_plan_has_arrays_per_state_and_verifies(plan):
    n = plan.summary["states"]
    assert plan.joint_positions.shape == (n, 13)
    assert plan.positions.shape[0] == n and plan.positions.shape[1] > 13
    assert plan.velocities.shape == (n, 13) and plan.accelerations.shape == (n, 13)
    assert set(plan.steps) == {"approach", "grasp", "fold", "release"}
    # Time grows within a step; a step starts where (and when) the last one stopped.
    dt = np.diff(plan.times)
    same_step = np.array([a == b for a, b in zip(plan.steps[:-1], plan.steps[1:])])
    assert np.all(dt[same_step] > 0) and np.all(dt >= 0)
    # The stated velocities agree with finite differences of the positions.
    fd = np.diff(plan.joint_positions, axis=0)[same_step] / dt[same_step][:, None]
    mid = 0.5 * (plan.velocities[1:] + plan.velocities[:-1])[same_step]
    assert np.max(np.abs(fd - mid)) < 0.05 * max(1.0, np.max(np.abs(mid)))
    assert plan.summary["valid"] is True
    result = fold_plan.verify(plan, robot=ROBOT)
    assert result.valid and result.violations == []
    assert "problems/towel.toml" in result.report["limits_source"]


def test_the_same_seed_gives_the_same_plan(plan):
    again = fold_plan.plan_fold(robot=ROBOT, x_f=0.4, seed=1)
    assert np.array_equal(again.joint_positions, plan.joint_positions)


def test_a_tampered_plan_is_refused(plan):
    doc = json.loads(plan.to_json())
    doc["robot_joints"][0], doc["robot_joints"][1] = doc["robot_joints"][1], doc["robot_joints"][0]
    with pytest.raises(fold_plan.FoldPlanError, match="robot_joints"):
        fold_plan.verify(doc, robot=ROBOT)
    doc = json.loads(plan.to_json())
    doc["problem"]["planner"]["tolerance"] = 1.0
    with pytest.raises(fold_plan.FoldPlanError, match="looser"):
        fold_plan.verify(doc, robot=ROBOT)
    # A state moved off the manifold: verify finds it.
    doc = json.loads(plan.to_json())
    k = len(doc["states"]) // 2
    doc["states"][k]["x"][3] += 0.2
    assert not fold_plan.verify(doc, robot=ROBOT).valid


def test_the_linear_and_circular_paths_are_the_analytic_ones():
    L, xf = 0.5, 0.1
    lin = fold_plan.fold_path("linear", length=2 * L, states=5, x_f=xf)
    assert lin.shape == (5, 3)
    expected = [(xf - L, 0.0), (xf - L / 2, L / 2), (xf, L), (xf + L / 2, L / 2), (xf + L, 0.0)]
    assert np.allclose(lin[:, :2], expected, atol=1e-12)
    circ = fold_plan.fold_path("circular", length=2 * L, states=41, x_f=xf)
    r = np.hypot(circ[:, 0] - xf, circ[:, 1])
    assert np.allclose(r, L, atol=1e-12)
    assert np.allclose(circ[[0, -1], 0], [xf - L, xf + L], atol=1e-12)


def test_the_physics_path_starts_at_the_edge_and_lays_it_on_the_far_end():
    p = fold_plan.fold_path("physics", eta=5.8e4, length=0.59, states=60)
    assert p.shape == (60, 3) and np.all(np.isfinite(p))
    L = 0.59 / 2
    assert abs(p[0, 0] + L) < 1e-3 and abs(p[0, 1]) < 2e-3
    assert abs(p[-1, 0] - L) < 1e-2
    assert p[:, 1].max() > 0.1


def test_hm_and_the_free_fold_test_invert_each_other():
    for eta in (1e3, 5.8e4, 1e6):
        h = fold_plan.hm(eta)
        assert 0 < h < 0.5
        assert abs(fold_plan.estimate_eta(h) / eta - 1) < 1e-6
    # h_m falls like eta^(-1/3) for long strips.
    assert abs(np.log(fold_plan.hm(1e5) / fold_plan.hm(1e4)) / np.log(10) + 1 / 3) < 0.02


def test_bad_input_raises_with_the_cli_sentence():
    with pytest.raises(fold_plan.FoldPlanError, match="eta"):
        fold_plan.hm(-1.0)
    with pytest.raises(fold_plan.FoldPlanError, match="spiral"):
        fold_plan.fold_path("spiral")
    with pytest.raises(fold_plan.FoldPlanError, match="not on the table"):
        fold_plan.plan_fold(robot=ROBOT, x_f=3.0)
    with pytest.raises(fold_plan.FoldPlanError, match="nowhere.urdf"):
        fold_plan.plan_fold(robot=ROOT / "nowhere.urdf")
    with pytest.raises(fold_plan.FoldPlanError, match="path does not use eta"):
        fold_plan.plan_fold(robot=ROBOT, path="linear", eta=1e4)


def test_a_sweep_gives_the_rows_of_the_command():
    rows = fold_plan.sweep(robot=ROBOT, x_f=(0.2, 0.5, 0.1), cases=(0, 3), jobs=2)
    assert [(r["x_f"], r["case"]) for r in rows] == [
        (x, c) for x in (0.2, 0.3, 0.4, 0.5) for c in (0, 3)
    ]
    # The command's CSV on the same grid (FOLD_PLAN_EXE names the binary; CI sets it):
    # the same cells feasible, the same reasons.
    exe = os.environ.get("FOLD_PLAN_EXE")
    if exe:
        out = subprocess.run(
            [exe, "sweep", "--robot", str(ROBOT), "--x-f", "0.2:0.5:0.1", "--cases", "0,3", "--quiet"],
            check=True, capture_output=True, text=True,
        ).stdout
        cli = list(csv.DictReader(io.StringIO(out)))
        assert [r["feasible"] == "true" for r in cli] == [r["feasible"] for r in rows]
        assert [r["reason"] for r in cli] == [r["reason"] for r in rows]
    # The towel at 0.4 m plans with every relaxation, and not without any.
    by = {(r["x_f"], r["case"]): r for r in rows}
    assert by[(0.4, 3)]["feasible"] and not by[(0.4, 0)]["feasible"]
    half = fold_plan.sweep(robot=ROBOT, x_f=(0.2, 0.5, 0.1), cases=(0, 3), shard=(1, 2))
    key = lambda r: (r["x_f"], r["case"], r["feasible"], r["reason"], r["states"])
    assert len(half) == 4 and {key(r) for r in half} <= {key(r) for r in rows}
    with pytest.raises(fold_plan.FoldPlanError, match="case 7"):
        fold_plan.sweep(robot=ROBOT, x_f=(0.2, 0.5, 0.1), cases=(7,))


def test_a_2d_sweep_gives_the_rows_of_the_command():
    # The folding line's yaw at 0 and 15 degrees (radians here, degrees at the command).
    step = math.radians(15)
    rows = fold_plan.sweep(robot=ROBOT, x_f=(0.3, 0.4, 0.1), yaw=(0.0, step, step), cases=(3,))
    # Grid values are rounded to 1e-9 (as the command's), so that 0.1 steps give 0.3.
    assert [(r["x_f"], r["case"]) for r in rows] == [(x, 3) for x in (0.3, 0.4) for _ in "ab"]
    assert [r["yaw_rad"] for r in rows] == pytest.approx([0.0, step] * 2, abs=1e-9)
    near = fold_plan.sweep(robot=ROBOT, x_f=(0.4, 0.4, 0.1), near_side=(0.2, 0.3, 0.1), cases=(3,))
    assert [(r["x_f"], r["near_side"]) for r in near] == [(0.4, 0.2), (0.4, 0.3)]
    exe = os.environ.get("FOLD_PLAN_EXE")
    if exe:
        out = subprocess.run(
            [exe, "sweep", "--robot", str(ROBOT), "--x-f", "0.3:0.4:0.1", "--yaw", "0:15:15",
             "--cases", "3", "--quiet"],
            check=True, capture_output=True, text=True,
        ).stdout
        cli = list(csv.DictReader(io.StringIO(out)))
        # (The command rounds its degrees, this its radians, to 1e-9.)
        assert [float(r["yaw_rad"]) for r in cli] == pytest.approx([r["yaw_rad"] for r in rows], abs=1e-9)
        assert [r["feasible"] == "true" for r in cli] == [r["feasible"] for r in rows]
        assert [r["reason"] for r in cli] == [r["reason"] for r in rows]
        assert [int(r["states"] or 0) for r in cli] == [r["states"] or 0 for r in rows]
    with pytest.raises(fold_plan.FoldPlanError, match="one second axis"):
        fold_plan.sweep(robot=ROBOT, x_f=(0.4, 0.4, 0.1), yaw=(0, 0, 1), near_side=(0.2, 0.2, 1))


def test_a_fold_sequence_sweeps_and_verifies_fold_by_fold(tmp_path):
    quarters = ROOT / "problems" / "towel-quarters.toml"
    # A sweep of the sequence: the problem's own line plans both folds.
    rows = fold_plan.sweep(robot=ROBOT, problem=quarters, x_f=(0.4, 0.4, 0.1), cases=(3,), jobs=1)
    assert rows[0]["feasible"], rows[0]["reason"]
    with pytest.raises(fold_plan.FoldPlanError, match="fold sequence of 2"):
        fold_plan.plan_fold(robot=ROBOT, problem=quarters)
    # verify on the command's plan file (FOLD_PLAN_EXE names the binary; CI sets it).
    exe = os.environ.get("FOLD_PLAN_EXE")
    if not exe:
        pytest.skip("FOLD_PLAN_EXE is not set: no plan file of a sequence to verify")
    out = tmp_path / "quarters.json"
    subprocess.run(
        [exe, "--robot", str(ROBOT), "--problem", str(quarters), "--out", str(out), "--quiet"],
        check=True,
    )
    doc = json.loads(out.read_text())
    result = fold_plan.verify(doc, robot=ROBOT)
    assert result.valid and result.violations == []
    assert [f["valid"] for f in result.report["folds"]] == [True, True]
    # A joint nudged mid fold 2: fold 2's report is invalid, every violation is fold 2's.
    states = [i for i, s in enumerate(doc["states"]) if s["fold"] == 2]
    doc["states"][states[len(states) // 2]]["x"][3] += 0.05
    result = fold_plan.verify(doc, robot=ROBOT)
    assert not result.valid
    assert [f["valid"] for f in result.report["folds"]] == [True, False]
    assert result.violations and all(v["fold"] == 2 for v in result.violations)
