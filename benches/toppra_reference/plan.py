"""The duration of a fold-plan plan against an independent time-optimal parametrisation of
the same geometric path by the PyPI toppra package (0.6.10).

    python3 benches/toppra_reference/plan.py PLAN.json robots/clopema.urdf \
        robots/clopema.joint_limits.yaml [--steps approach,grasp,fold,release]

For each step (fold-plan starts and ends every step at rest) the robot joints' positions
of the plan's states are interpolated by toppra's own cubic spline over their own chord
length, and timed from rest to rest under the URDF's velocity limits and the YAML's
acceleration limits (both read here, not from fold-plan), with the acceleration limits
imposed at both ends of each interval (toppra's Interpolation scheme) on a grid of
2 points per plan state. Prints each step's two durations and their ratio.

fold-plan also limits the tool speed while a gripper holds the garment, which toppra
cannot express; compare the held steps on a plan made with a problem whose
garment.max_tool_speed is too large to bind (docs/benchmarks.md).
"""
import json
import sys
import xml.etree.ElementTree as ET

import numpy as np
import toppra as ta
import toppra.algorithm as algo
import toppra.constraint as constraint
import yaml


def limits(urdf_path, yaml_path, names):
    root = ET.parse(urdf_path).getroot()
    vel = {}
    for j in root.iter("joint"):
        lim = j.find("limit")
        if lim is not None and lim.get("velocity") is not None:
            vel[j.get("name")] = float(lim.get("velocity"))
    acc = yaml.safe_load(open(yaml_path))["joint_limits"]
    v = np.array([vel[n] for n in names])
    a = np.array([acc[n]["max_acceleration"] for n in names])
    return v, a


def step_duration(q, vmax, amax):
    # Drop states that repeat the one before (a step's boundary state).
    keep = [0]
    for i in range(1, len(q)):
        if np.linalg.norm(q[i] - q[keep[-1]]) > 1e-12:
            keep.append(i)
    q = q[keep]
    if len(q) < 2:
        return 0.0
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(q, axis=0), axis=1))])
    path = ta.SplineInterpolator(s, q)
    grid = np.linspace(0.0, s[-1], 2 * len(q) + 1)
    inst = algo.TOPPRA(
        [
            constraint.JointVelocityConstraint(np.stack([-vmax, vmax], axis=1)),
            constraint.JointAccelerationConstraint(
                np.stack([-amax, amax], axis=1),
                discretization_scheme=constraint.DiscretizationType.Interpolation,
            ),
        ],
        path,
        gridpoints=grid,
        solver_wrapper="seidel",
    )
    traj = inst.compute_trajectory(0.0, 0.0)
    if traj is None:
        raise RuntimeError("toppra found no parametrisation")
    return float(traj.duration)


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    steps = ["approach", "grasp", "fold", "release"]
    for a in sys.argv[1:]:
        if a.startswith("--steps="):
            steps = a.split("=", 1)[1].split(",")
    plan_path, urdf, yml = args
    plan = json.load(open(plan_path))
    names = plan["robot_joints"]
    n = len(names)
    vmax, amax = limits(urdf, yml, names)
    total_ours, total_ref = 0.0, 0.0
    for step in steps:
        states = [s for s in plan["states"] if s["step"] == step]
        q = np.array([s["x"][:n] for s in states])
        ours = states[-1]["t"] - states[0]["t"]
        ref = step_duration(q, vmax, amax)
        total_ours += ours
        total_ref += ref
        print(f"{step:9s} fold-plan {ours:8.3f} s  toppra {ref:8.3f} s  ratio {ours / ref:6.3f}")
    print(f"{'total':9s} fold-plan {total_ours:8.3f} s  toppra {total_ref:8.3f} s  ratio {total_ours / total_ref:6.3f}")


if __name__ == "__main__":
    main()
