//! Numerical inverse kinematics of one arm of any number of joints (six or more for a
//! full pose) with the rest of the robot held (the torso and the other arm), for the
//! IK-based baseline planner ([`crate::baseline`], FOLD-TASK.md 5).
//!
//! Why numerical and not closed form: the MA1400 wrist is not spherical (the B and T axes
//! are 30 mm apart, ROBOT-DATA.md), so the textbook decoupling into a position problem for
//! the wrist centre and an orientation problem for the wrist does not apply, and an exact
//! solver for a general 6R arm (a degree-16 polynomial, Raghavan and Roth 1993; Husty et
//! al. 2007) is a project of its own whose numerics would still need Newton polishing.
//! Along a discretised path every call has a warm start (the previous path point's
//! solution), where Newton converges in two or three iterations, and distinct branches
//! come from several seeds. The solver is Levenberg-Marquardt on the 6 x n arm Jacobian
//! (Wampler 1986, Nakamura and Hanafusa 1986 for damped least squares; the adaptive
//! damping of Marquardt 1963): dq = -(J^T J + mu I)^-1 J^T e (n x n, so a redundant arm
//! takes the damped least-squares step of smallest norm) with e the same residual as
//! the task closure (position difference, and the rotation vector log(R_fk R_target^T)
//! whose Jacobian is J_l^-1(e) times the angular rows), mu divided by 10 after a step that
//! lowers ||e|| and multiplied by 10 after one that does not, so it ends as plain Newton
//! with quadratic convergence to 1e-10. Steps are limited to
//! [`IkSolveOptions::max_step`] per joint and iterates are kept inside the joint limits; a
//! pose reachable only outside the limits therefore never converges and is reported as no
//! solution, never as a clamped, wrong pose.

use nalgebra::{DMatrix, DVector, Isometry3, Matrix3, Vector3, Vector6};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::so3::{inverse_left_jacobian, log_so3};
use super::{FkData, FrameId, Robot};

/// Fewest joints an arm needs to reach a full 6-D pose.
pub const MIN_ARM_DOF: usize = 6;

/// One arm of a robot: the gripper frame and the joints that move it apart from the held
/// ones (the torso), with their limits.
#[derive(Debug, Clone)]
pub struct ArmChain {
    frame: FrameId,
    joints: Vec<usize>,
    lower: Vec<f64>,
    upper: Vec<f64>,
}

/// Why a frame's chain cannot be solved by the arm IK.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ArmChainError {
    /// Fewer than [`MIN_ARM_DOF`] joints move the frame besides the held ones.
    #[error("frame '{frame}' is moved by {count} joints besides the held ones; the arm IK needs at least 6 for a full pose")]
    JointCount {
        /// The frame.
        frame: String,
        /// Joints that move it.
        count: usize,
    },
    /// A joint of the arm has no finite, non-empty range (seeds are drawn inside it).
    #[error("joint '{joint}' has limits [{lower}, {upper}]; the arm IK needs finite limits with lower < upper")]
    Limits {
        /// The joint.
        joint: String,
        /// Its lower limit.
        lower: f64,
        /// Its upper limit.
        upper: f64,
    },
}

impl ArmChain {
    /// The arm that moves `frame`: the active joints of its chain except those in `held`
    /// (configuration indices, e.g. the torso and the SRDF's passive joints). Refused
    /// with fewer than six, or a joint without finite limits, lower below upper.
    pub fn new(robot: &Robot, frame: FrameId, held: &[usize]) -> Result<ArmChain, ArmChainError> {
        let joints: Vec<usize> = robot
            .chain_of(frame)
            .filter(|j| !held.contains(j))
            .collect();
        if joints.len() < MIN_ARM_DOF {
            return Err(ArmChainError::JointCount {
                frame: robot.frame_name(frame).to_string(),
                count: joints.len(),
            });
        }
        let (lo, hi) = (robot.lower_limits(), robot.upper_limits());
        if let Some(&j) = joints
            .iter()
            .find(|&&j| !(lo[j].is_finite() && hi[j].is_finite() && lo[j] < hi[j]))
        {
            // Seeds are drawn inside the limits: they must bound a non-empty interval.
            return Err(ArmChainError::Limits {
                joint: robot.joint_names()[j].to_string(),
                lower: lo[j],
                upper: hi[j],
            });
        }
        Ok(ArmChain {
            frame,
            lower: joints.iter().map(|&j| lo[j]).collect(),
            upper: joints.iter().map(|&j| hi[j]).collect(),
            joints,
        })
    }

    /// The gripper frame.
    pub fn frame(&self) -> FrameId {
        self.frame
    }

    /// Number of joints of the arm.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// Configuration indices of the arm's joints, root first.
    pub fn joints(&self) -> &[usize] {
        &self.joints
    }

    /// Joint limits of the arm, root first.
    pub fn limits(&self) -> (&[f64], &[f64]) {
        (&self.lower, &self.upper)
    }

    /// The arm's joint values in configuration `q`.
    pub fn get(&self, q: &[f64]) -> Vec<f64> {
        self.joints.iter().map(|&j| q[j]).collect()
    }

    /// Writes the arm's joint values into configuration `q`.
    pub fn set(&self, q: &mut [f64], values: &[f64]) {
        for (j, v) in self.joints.iter().zip(values) {
            q[*j] = *v;
        }
    }
}

/// Settings of [`solve_arm_ik`].
#[derive(Debug, Clone, PartialEq)]
pub struct IkSolveOptions {
    /// Convergence: ||position error|| and ||rotation vector|| both at most this (m, rad).
    pub tolerance: f64,
    /// Iteration limit (accepted and rejected steps together).
    pub max_iterations: usize,
    /// Largest change of any joint in one step, rad.
    pub max_step: f64,
    /// Initial Levenberg-Marquardt damping mu (on J^T J).
    pub initial_damping: f64,
}

impl Default for IkSolveOptions {
    fn default() -> Self {
        IkSolveOptions {
            tolerance: 1e-10,
            max_iterations: 100,
            max_step: 0.5,
            initial_damping: 1e-3,
        }
    }
}

/// Reusable buffers of the solver.
#[derive(Debug, Clone)]
pub struct IkScratch {
    fk: FkData,
    jac: DMatrix<f64>,
    trial: Vec<f64>,
}

impl IkScratch {
    /// Buffers sized for `robot`.
    pub fn new(robot: &Robot) -> IkScratch {
        IkScratch {
            fk: FkData::new(robot),
            jac: DMatrix::zeros(6, robot.dof()),
            trial: vec![0.0; robot.dof()],
        }
    }
}

/// Why [`solve_arm_ik_in`] stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IkStop {
    /// Within the tolerance and the joint limits.
    Converged,
    /// The iteration limit was reached (unreachable, or reachable only outside the limits).
    IterationLimit,
    /// Damping grew without any step lowering the error (a local minimum off the pose).
    Stalled,
    /// Forward kinematics failed or produced a non-finite value.
    NonFinite,
}

/// Position and rotation error of `frame` against the target, and the 6 x n Jacobian of
/// that error with respect to the arm's joints (rows: 3 position, 3 rotation vector).
fn residual(
    robot: &Robot,
    arm: &ArmChain,
    target: &(Vector3<f64>, Matrix3<f64>),
    q: &[f64],
    s: &mut IkScratch,
    jac: Option<&mut DMatrix<f64>>,
) -> Option<Vector6<f64>> {
    robot.forward_kinematics(q, &mut s.fk).ok()?;
    let pose = s.fk.pose(arm.frame);
    let r_fk: Matrix3<f64> = pose.rotation.to_rotation_matrix().into_inner();
    let e_rot = log_so3(&(r_fk * target.1.transpose()));
    let e_pos = pose.translation.vector - target.0;
    let e = Vector6::new(e_pos.x, e_pos.y, e_pos.z, e_rot.x, e_rot.y, e_rot.z);
    if !e.iter().all(|v| v.is_finite()) {
        return None;
    }
    if let Some(j6) = jac {
        robot.frame_jacobian(&s.fk, arm.frame, &mut s.jac).ok()?;
        let jinv = inverse_left_jacobian(&e_rot);
        for (c, &j) in arm.joints.iter().enumerate() {
            let lin = s.jac.fixed_view::<3, 1>(0, j);
            let ang: Vector3<f64> = jinv * s.jac.fixed_view::<3, 1>(3, j);
            for r in 0..3 {
                j6[(r, c)] = lin[r];
                j6[(r + 3, c)] = ang[r];
            }
        }
    }
    Some(e)
}

fn converged(e: &Vector6<f64>, tol: f64) -> bool {
    e.fixed_rows::<3>(0).norm() <= tol && e.fixed_rows::<3>(3).norm() <= tol
}

/// In-place kernel of [`solve_arm_ik`]: `q` (a full configuration, length dof) holds the
/// seed on entry; on [`IkStop::Converged`] its arm joints hold the solution (inside the
/// joint limits, FK within `opts.tolerance` of the target) and every other joint is
/// unchanged. On any other stop `q` holds the last iterate, which is not a solution.
pub fn solve_arm_ik_in(
    robot: &Robot,
    arm: &ArmChain,
    target: &Isometry3<f64>,
    q: &mut [f64],
    opts: &IkSolveOptions,
    s: &mut IkScratch,
) -> IkStop {
    let target = (
        target.translation.vector,
        target.rotation.to_rotation_matrix().into_inner(),
    );
    solve_target(robot, arm, &target, q, opts, s)
}

fn solve_target(
    robot: &Robot,
    arm: &ArmChain,
    target: &(Vector3<f64>, Matrix3<f64>),
    q: &mut [f64],
    opts: &IkSolveOptions,
    s: &mut IkScratch,
) -> IkStop {
    if q.len() != robot.dof() {
        return IkStop::NonFinite;
    }
    // A seed is only a starting point: bring it inside the limits.
    for (i, &j) in arm.joints.iter().enumerate() {
        q[j] = q[j].clamp(arm.lower[i], arm.upper[i]);
    }
    let n = arm.dof();
    let mut jac = DMatrix::zeros(6, n);
    let mut jac_new = DMatrix::zeros(6, n);
    let Some(mut e) = residual(robot, arm, target, q, s, Some(&mut jac)) else {
        return IkStop::NonFinite;
    };
    let mut cost = e.norm_squared();
    let mut mu = opts.initial_damping;
    for _ in 0..opts.max_iterations {
        if converged(&e, opts.tolerance) {
            return IkStop::Converged;
        }
        let jt = jac.transpose();
        let a = &jt * &jac + DMatrix::<f64>::identity(n, n) * mu;
        let g: DVector<f64> = &jt * e;
        let Some(ch) = a.cholesky() else {
            mu *= 10.0;
            continue;
        };
        let mut dq = -ch.solve(&g);
        let big = dq.amax();
        if !big.is_finite() {
            return IkStop::NonFinite;
        }
        if big > opts.max_step {
            dq *= opts.max_step / big;
        }
        s.trial.copy_from_slice(q);
        for (i, &j) in arm.joints.iter().enumerate() {
            s.trial[j] = (q[j] + dq[i]).clamp(arm.lower[i], arm.upper[i]);
        }
        let trial = std::mem::take(&mut s.trial);
        let e_new = residual(robot, arm, target, &trial, s, Some(&mut jac_new));
        match e_new {
            Some(en) if en.norm_squared() < cost => {
                q.copy_from_slice(&trial);
                e = en;
                std::mem::swap(&mut jac, &mut jac_new);
                cost = e.norm_squared();
                mu = (mu * 0.1).max(1e-15);
            }
            _ => {
                mu *= 10.0;
                if mu > 1e8 {
                    s.trial = trial;
                    return IkStop::Stalled;
                }
            }
        }
        s.trial = trial;
    }
    if converged(&e, opts.tolerance) {
        IkStop::Converged
    } else {
        IkStop::IterationLimit
    }
}

/// Solves the IK of one arm from `seed` (a full configuration; every joint but the arm's
/// is held at its seed value): the full configuration with the arm's joints such that the
/// pose of `arm.frame()` equals `target` (base frame) within `opts.tolerance`, inside the
/// joint limits, or `None`.
pub fn solve_arm_ik(
    robot: &Robot,
    arm: &ArmChain,
    target: &Isometry3<f64>,
    seed: &[f64],
    opts: &IkSolveOptions,
) -> Option<Vec<f64>> {
    let mut q = seed.to_vec();
    let mut s = IkScratch::new(robot);
    (solve_arm_ik_in(robot, arm, target, &mut q, opts, &mut s) == IkStop::Converged).then_some(q)
}

/// Deterministic arm seeds from the joint ranges alone (no robot's constants): the seed's
/// own arm values, the limit-clamped zero, then [`HALTON_SEEDS`] points of the Halton
/// sequence (bases 2, 3, 5, ...) spread over the box of the joint limits, each also with
/// the first (base) joint at its seed value, so that every branch near the current
/// heading is tried.
pub fn fixed_arm_seeds(arm: &ArmChain, seed: &[f64]) -> Vec<Vec<f64>> {
    const PRIMES: [u64; 16] = [2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53];
    let base = arm.get(seed);
    let n = arm.dof();
    let clamp = |v: &mut Vec<f64>| {
        for ((x, lo), hi) in v.iter_mut().zip(&arm.lower).zip(&arm.upper) {
            *x = x.clamp(*lo, *hi);
        }
    };
    let mut zero = vec![0.0; n];
    clamp(&mut zero);
    let mut out = vec![base.clone(), zero];
    for k in 1..=HALTON_SEEDS as u64 {
        let mut v: Vec<f64> = (0..n)
            .map(|i| {
                let f = radical_inverse(k, PRIMES[i % PRIMES.len()]);
                arm.lower[i] + f * (arm.upper[i] - arm.lower[i])
            })
            .collect();
        out.push(v.clone());
        v[0] = base[0];
        clamp(&mut v);
        out.push(v);
    }
    out
}

/// Halton points per arm in [`fixed_arm_seeds`] (each used twice: as drawn, and turned to
/// the seed's base-joint value).
pub const HALTON_SEEDS: usize = 8;

/// The van der Corput radical inverse of `k` in base `b`, in [0, 1).
fn radical_inverse(mut k: u64, b: u64) -> f64 {
    let (mut f, mut r) = (1.0, 0.0);
    while k > 0 {
        f /= b as f64;
        r += f * (k % b) as f64;
        k /= b;
    }
    r
}

/// Distinct IK solutions (branches) of one arm for `target`: solved from
/// [`fixed_arm_seeds`] and `random_seeds` uniform random arm configurations (ChaCha8,
/// `rng_seed`); solutions whose arm joints all lie within `distinct` rad of an earlier
/// one are dropped. Every returned configuration is a converged [`solve_arm_ik`] result.
#[allow(clippy::too_many_arguments)]
pub fn arm_ik_branches(
    robot: &Robot,
    arm: &ArmChain,
    target: &Isometry3<f64>,
    seed: &[f64],
    random_seeds: usize,
    rng_seed: u64,
    distinct: f64,
    opts: &IkSolveOptions,
    s: &mut IkScratch,
) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(rng_seed);
    let mut seeds = fixed_arm_seeds(arm, seed);
    for _ in 0..random_seeds {
        let v: Vec<f64> = (0..arm.dof())
            .map(|i| rng.random_range(arm.lower[i]..arm.upper[i]))
            .collect();
        seeds.push(v);
    }
    let target = (
        target.translation.vector,
        target.rotation.to_rotation_matrix().into_inner(),
    );
    let mut out: Vec<Vec<f64>> = Vec::new();
    let mut q = seed.to_vec();
    for sd in &seeds {
        q.copy_from_slice(seed);
        arm.set(&mut q, sd);
        if solve_target(robot, arm, &target, &mut q, opts, s) != IkStop::Converged {
            continue;
        }
        let new = arm.get(&q);
        if out
            .iter()
            .all(|o| joint_distance(&arm.get(o), &new) > distinct)
        {
            out.push(q.clone());
        }
    }
    out
}

/// Largest joint difference of two arm configurations, rad.
pub fn joint_distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Target given as a position and a rotation matrix (the form of the fold task's
/// gripper poses), solved in place like [`solve_arm_ik_in`].
pub fn solve_arm_ik_matrix(
    robot: &Robot,
    arm: &ArmChain,
    position: &Vector3<f64>,
    rotation: &Matrix3<f64>,
    q: &mut [f64],
    opts: &IkSolveOptions,
    s: &mut IkScratch,
) -> IkStop {
    solve_target(robot, arm, &(*position, *rotation), q, opts, s)
}
