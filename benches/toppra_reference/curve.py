"""Reference durations from the PyPI toppra package (0.6.10) for the paths of
src/planner/toppra.rs's tests: `python3 benches/toppra_reference/curve.py`.

The curve q(s) = (cos s, sin s, s^2 / 4), s in [0, 3], velocity limits (1, 0.8, 1.5),
acceleration limits (2, 2, 1), rest to rest, on the same uniform grids as the tests.
"""
import numpy as np
import toppra as ta
import toppra.constraint as constraint
import toppra.algorithm as algo


class Curve(ta.interpolator.AbstractGeometricPath):
    def __call__(self, ss, order=0):
        ss = np.atleast_1d(np.asarray(ss, dtype=float))
        if order == 0:
            out = np.stack([np.cos(ss), np.sin(ss), 0.25 * ss**2], axis=1)
        elif order == 1:
            out = np.stack([-np.sin(ss), np.cos(ss), 0.5 * ss], axis=1)
        else:
            out = np.stack([-np.cos(ss), -np.sin(ss), 0.5 * np.ones_like(ss)], axis=1)
        return out

    @property
    def dof(self):
        return 3

    @property
    def path_interval(self):
        return np.array([0.0, 3.0])


vlim = np.array([[-1.0, 1.0], [-0.8, 0.8], [-1.5, 1.5]])
alim = np.array([[-2.0, 2.0], [-2.0, 2.0], [-1.0, 1.0]])
for n in (1500, 3000):
    grid = np.linspace(0.0, 3.0, n + 1)
    inst = algo.TOPPRA(
        [constraint.JointVelocityConstraint(vlim),
         constraint.JointAccelerationConstraint(alim, discretization_scheme=constraint.DiscretizationType.Collocation)],
        Curve(), gridpoints=grid, solver_wrapper="seidel")
    sdd, sd, _ = inst.compute_parameterization(0, 0)
    xs = sd**2
    t = np.sum(2 * np.diff(grid) / (np.sqrt(xs[:-1]) + np.sqrt(xs[1:])))
    print(f"grid {n}: duration {t:.6f} s")
