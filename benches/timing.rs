//! TOPP-RA (`planner::toppra::parametrise`) against the convex formulation solved as a
//! second-order cone programme (`planner::convex_topp::parametrise_socp`) on the main
//! job's grids: the towel (problems/towel.toml, x_f = 0.4) on CloPeMa
//! (robots/clopema.urdf with robots/clopema.joint_limits.yaml), planned with seeds 1-3.
//! For each step, the robot joints of the plan's states (repeated states dropped) are
//! joined by a natural cubic spline over their cumulative chord length, sampled at two
//! grid points per state; limits: the robot's velocity and acceleration limits, the
//! interpolation scheme, rest to rest.
//!
//! Prints, once per grid and outside the timed loops, its size and both durations;
//! criterion times the two solvers.
//!
//! cargo bench --bench timing

use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use fold_plan::fold::{plan_fold, FoldPlanOptions};
use fold_plan::planner::convex_topp::parametrise_socp;
use fold_plan::planner::spline::CubicSpline;
use fold_plan::planner::toppra::{parametrise, JointBounds, PathGrid, Scheme};
use fold_plan::robot::{JointLimitsFile, Robot, Srdf};
use fold_plan::task::{build_path, FoldSpec, FoldTask, StepKind};
use std::hint::black_box;

/// One step's grid, named `seed<k>/<step>/<grid points>`.
struct Case {
    name: String,
    path: PathGrid,
}

/// The grid of a step through `states` (robot joints), or None if the step does not move.
fn grid(states: &[Vec<f64>]) -> Option<PathGrid> {
    let mut knots: Vec<Vec<f64>> = Vec::new();
    let mut s: Vec<f64> = Vec::new();
    for q in states {
        let chord = match knots.last() {
            None => 0.0,
            Some(p) => p
                .iter()
                .zip(q)
                .map(|(a, b)| (b - a).powi(2))
                .sum::<f64>()
                .sqrt(),
        };
        if knots.is_empty() || chord > 0.0 {
            s.push(s.last().map_or(0.0, |l| l + chord));
            knots.push(q.clone());
        }
    }
    let n = 2 * knots.len();
    let len = *s.last()?;
    let spline = CubicSpline::natural(s, knots)?;
    let dim = spline.dim();
    let (mut y, mut d1, mut d2) = (vec![0.0; dim], vec![0.0; dim], vec![0.0; dim]);
    let mut path = PathGrid {
        s: (0..n).map(|k| len * k as f64 / (n - 1) as f64).collect(),
        dq: Vec::with_capacity(n),
        ddq: Vec::with_capacity(n),
        sd_max: vec![],
        acceleration_scale: vec![],
    };
    for &g in &path.s {
        spline.eval(g, &mut y, &mut d1, &mut d2);
        path.dq.push(d1.clone());
        path.ddq.push(d2.clone());
    }
    Some(path)
}

fn cases() -> (Vec<Case>, JointBounds) {
    let dir = env!("CARGO_MANIFEST_DIR");
    let robot = Robot::from_urdf_file(format!("{dir}/robots/clopema.urdf")).unwrap();
    let file = format!("{dir}/robots/clopema.joint_limits.yaml");
    let limits = JointLimitsFile::load(&robot, Path::new(&file)).unwrap();
    let robot = robot.with_joint_limits(&limits);
    let srdf = Srdf::from_file(format!("{dir}/robots/clopema.srdf"), &robot).unwrap();
    let mut spec = FoldSpec::from_file(format!("{dir}/problems/towel.toml")).unwrap();
    spec.fold.x_f = 0.4;
    let fold_path = build_path(&spec).unwrap();
    let task = Arc::new(FoldTask::new(Arc::new(robot), &srdf, spec, fold_path).unwrap());
    let robot = task.robot();
    let nr = robot.dof();
    let bounds = JointBounds {
        velocity: robot.velocity_limits(),
        acceleration: robot
            .acceleration_limits()
            .iter()
            .map(|a| a.unwrap_or(f64::INFINITY))
            .collect(),
        scheme: Scheme::Interpolation,
    };
    let mut out = Vec::new();
    for seed in 1..=3 {
        let opts = FoldPlanOptions::from_task(&task).with_seed(seed);
        let (plan, _, _) = plan_fold(&task, &opts, None).expect("the main job plans");
        for step in [
            StepKind::Approach,
            StepKind::Grasp,
            StepKind::Fold,
            StepKind::Release,
        ] {
            let states: Vec<Vec<f64>> = plan
                .step_states(step)
                .map(|(_, st)| st.x[..nr].to_vec())
                .collect();
            if let Some(path) = grid(&states) {
                let name = format!("seed{seed}/{}/{}", step.name(), path.s.len());
                out.push(Case { name, path });
            }
        }
    }
    (out, bounds)
}

fn timing(c: &mut Criterion) {
    let (cases, bounds) = cases();
    eprintln!("grid                     points  TOPP-RA s     SOCP s        SOCP/TOPP-RA");
    let mut solved = Vec::new();
    for case in &cases {
        let r = parametrise(&case.path, &bounds, 0.0, 0.0);
        let p = parametrise_socp(&case.path, &bounds, 0.0, 0.0);
        match (&r, &p) {
            (Ok(r), Ok(p)) => {
                eprintln!(
                    "{:<24} {:>6}  {:<12.6}  {:<12.6}  {:.7}",
                    case.name,
                    case.path.s.len(),
                    r.duration(),
                    p.duration(),
                    p.duration() / r.duration()
                );
                solved.push(case);
            }
            _ => eprintln!(
                "{}: TOPP-RA {:?}, SOCP {:?} (not timed)",
                case.name,
                r.as_ref().map(|r| r.duration()),
                p.as_ref().map(|p| p.duration())
            ),
        }
    }
    let mut group = c.benchmark_group("timing");
    group
        .sample_size(10)
        .warm_up_time(Duration::from_millis(300))
        .measurement_time(Duration::from_secs(1));
    for case in solved {
        group.bench_with_input(
            BenchmarkId::new("toppra", &case.name),
            &case.path,
            |b, g| b.iter(|| parametrise(black_box(g), &bounds, 0.0, 0.0).unwrap()),
        );
        group.bench_with_input(BenchmarkId::new("socp", &case.name), &case.path, |b, g| {
            b.iter(|| parametrise_socp(black_box(g), &bounds, 0.0, 0.0).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, timing);
criterion_main!(benches);
