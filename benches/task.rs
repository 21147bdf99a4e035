//! Fold-task closure benchmarks: F + J at a state on the manifold, one projection from a
//! perturbation of 1 cm / 0.05 rad scale, and J J^T of the task's J (12 x 19) by nalgebra
//! and by `manifold::gram`, which the bounded projections and the self-motion use.
//!
//! cargo bench --bench task

use std::sync::Arc;

use criterion::{criterion_group, criterion_main, Criterion};
use fold_plan::manifold::{gram, project, Constraint, ProjectOptions, ProjectScratch, WithLocks};
use fold_plan::robot::Robot;
use fold_plan::task::{build_path, Endpoint, FoldSpec, FoldTask, PathKind, StepKind};
use nalgebra::DMatrix;
use rand::{RngExt, SeedableRng};
use std::hint::black_box;

fn task() -> FoldTask {
    let dir = env!("CARGO_MANIFEST_DIR");
    let robot = Arc::new(Robot::from_urdf_file(format!("{dir}/robots/clopema.urdf")).unwrap());
    let mut spec = FoldSpec::towel();
    spec.fold.path = PathKind::Circular;
    let path = build_path(&spec).unwrap();
    FoldTask::new(robot, &fold_plan::robot::Srdf::empty("bench"), spec, path).unwrap()
}

fn closure(c: &mut Criterion) {
    let task = task();
    let goal = task.sample_endpoint(Endpoint::FoldEnd, 300, 1);
    let x = goal.states[0].clone();
    let mut f = vec![0.0; 12];
    let mut j = DMatrix::zeros(12, 19);
    let mut ws = task.workspace();
    c.bench_function("task_F_plus_J", |b| {
        b.iter(|| {
            task.eval(black_box(&x), &mut f, &mut ws);
            task.jacobian(black_box(&x), &mut j, &mut ws);
        })
    });
    let mut jjt = DMatrix::zeros(12, 12);
    c.bench_function("task_JJt_nalgebra", |b| {
        b.iter(|| black_box(black_box(&j) * j.transpose()))
    });
    c.bench_function("task_JJt_gram", |b| {
        b.iter(|| {
            gram(12, 19, black_box(j.as_slice()), &mut jjt);
            black_box(&jjt);
        })
    });
    let locks = task.step(StepKind::Fold).lock_values(&x);
    let con = WithLocks::new(&task, &locks);
    let mut s = ProjectScratch::for_constraint(&con);
    let opts = ProjectOptions {
        tolerance: 1e-10,
        ..Default::default()
    };
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
    let perturbed: Vec<Vec<f64>> = (0..64)
        .map(|_| {
            let mut y = x.clone();
            for v in y.iter_mut().take(17) {
                *v += rng.random_range(-0.05..0.05);
            }
            y
        })
        .collect();
    let mut k = 0;
    c.bench_function("task_projection_from_perturbation", |b| {
        b.iter(|| {
            let mut y = perturbed[k % perturbed.len()].clone();
            k += 1;
            black_box(project(&con, &mut y, &opts, &mut s))
        })
    });
}

criterion_group!(benches, closure);
criterion_main!(benches);
