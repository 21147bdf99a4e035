//! The main job's largest stage: the towel's fold (CloPeMa as the tool loads it,
//! problems/towel.toml, x_f = 0.4, the physics path, all relaxations) followed back by
//! continuation from a state at the fold's end to p = 0, as a backward attempt does it
//! (self-motion, range pulls and the increments' checks included), from the nearest
//! home of the 20 fold ends sampled with seed 1 whose fold completes. One thread: the
//! continuation is sequential.
//!
//! cargo bench --bench fold

use std::sync::Arc;

use criterion::{criterion_group, criterion_main, Criterion};
use fold_plan::fold::continuation::follow_coordinate;
use fold_plan::fold::FoldPlanOptions;
use fold_plan::planner::geodesic::dist;
use fold_plan::robot::{JointLimitsFile, Robot, Srdf};
use fold_plan::task::{build_path, Endpoint, FoldSpec, FoldTask, StepKind};
use std::hint::black_box;

fn task() -> FoldTask {
    let dir = env!("CARGO_MANIFEST_DIR");
    let robot = Robot::from_urdf_file(format!("{dir}/robots/clopema.urdf")).unwrap();
    let limits_file = format!("{dir}/robots/clopema.joint_limits.yaml");
    let limits = JointLimitsFile::load(&robot, std::path::Path::new(&limits_file)).unwrap();
    let robot = Arc::new(robot.with_joint_limits(&limits));
    let srdf = Srdf::from_file(format!("{dir}/robots/clopema.srdf"), &robot).unwrap();
    let mut spec = FoldSpec::from_file(format!("{dir}/problems/towel.toml")).unwrap();
    spec.fold.x_f = 0.4;
    let path = build_path(&spec).unwrap();
    FoldTask::new(robot, &srdf, spec, path).unwrap()
}

fn fold(c: &mut Criterion) {
    let task = task();
    let opts = FoldPlanOptions::from_task(&task).follow;
    let step = task.step(StepKind::Fold);
    let nr = task.robot().dof();
    let mut ends = task.sample_endpoint(Endpoint::FoldEnd, 20, 1).states;
    ends.sort_by(|a, b| dist(&a[..nr], task.home()).total_cmp(&dist(&b[..nr], task.home())));
    let follow =
        |end: &[f64]| follow_coordinate(&task, step, end, task.fold_index(), 0.0, &[], &opts);
    let end = ends
        .iter()
        .find(|e| follow(e).is_ok())
        .expect("a fold end of seed 1 whose fold completes")
        .clone();
    let states = follow(&end).unwrap().len();
    c.bench_function(
        &format!("fold continuation towel x_f=0.4 ({states} states)"),
        |b| b.iter(|| black_box(follow(black_box(&end)))),
    );
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(30);
    targets = fold
}
criterion_main!(benches);
