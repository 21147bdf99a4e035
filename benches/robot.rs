//! Kinematics and collision micro-benchmarks on robots/clopema.urdf.
//!
//! cargo bench --bench robot

use criterion::{criterion_group, criterion_main, Criterion};
use fold_plan::collision::{AllowedPairs, CollisionModel, EnvObject, Exceptions};
use fold_plan::robot::{FkData, Robot};
use nalgebra::DMatrix;
use std::hint::black_box;

fn setup() -> (Robot, CollisionModel) {
    let dir = env!("CARGO_MANIFEST_DIR");
    let robot = Robot::from_urdf_file(format!("{dir}/robots/clopema.urdf")).unwrap();
    let srdf =
        fold_plan::robot::Srdf::from_file(format!("{dir}/robots/clopema.srdf"), &robot).unwrap();
    let allowed = AllowedPairs::from_srdf(&srdf, &robot);
    let table = EnvObject::table("table", 0.0, -1.2, 0.777, 2.4, 0.9, 0.0).unwrap();
    let model = CollisionModel::new(&robot, &allowed, vec![table]).unwrap();
    (robot, model)
}

fn kinematics(c: &mut Criterion) {
    let (robot, _) = setup();
    let mut fk = FkData::new(&robot);
    let q = [
        0.3, -0.4, 0.5, 0.2, 0.1, 0.7, -0.3, 0.4, 0.6, -0.2, 0.3, 0.8, 0.2,
    ];
    c.bench_function("fk_all_links", |b| {
        b.iter(|| robot.forward_kinematics(black_box(&q), &mut fk).unwrap())
    });
    robot.forward_kinematics(&q, &mut fk).unwrap();
    let (e1, e2) = (robot.frame("r1_ee").unwrap(), robot.frame("r2_ee").unwrap());
    let mut j1 = DMatrix::zeros(6, 13);
    let mut j2 = DMatrix::zeros(6, 13);
    c.bench_function("jacobians_both_ee", |b| {
        b.iter(|| {
            robot.frame_jacobian(black_box(&fk), e1, &mut j1).unwrap();
            robot.frame_jacobian(black_box(&fk), e2, &mut j2).unwrap();
        })
    });
}

fn collision(c: &mut Criterion) {
    let (robot, model) = setup();
    let mut fk = FkData::new(&robot);
    let mut s = model.scratch();
    let ex = Exceptions::none();
    let free = [0.0; 13];
    let colliding = [
        0.0, 1.2, 0.6, 0.4, 0.1, -0.4, -0.6, -0.7, -0.5, -0.1, 0.1, 1.5, 1.1,
    ];
    robot.forward_kinematics(&free, &mut fk).unwrap();
    assert!(model.is_free(&fk, &ex, &mut s));
    c.bench_function("collision_check_free_state", |b| {
        b.iter(|| black_box(model.is_free(black_box(&fk), &ex, &mut s)))
    });
    c.bench_function("fk_plus_collision_check_free_state", |b| {
        b.iter(|| {
            robot.forward_kinematics(black_box(&free), &mut fk).unwrap();
            black_box(model.is_free(&fk, &ex, &mut s))
        })
    });
    robot.forward_kinematics(&colliding, &mut fk).unwrap();
    assert!(!model.is_free(&fk, &ex, &mut s));
    c.bench_function("collision_check_colliding_state", |b| {
        b.iter(|| black_box(model.is_free(black_box(&fk), &ex, &mut s)))
    });
    c.bench_function("collision_report_colliding_state", |b| {
        b.iter(|| black_box(model.colliding_pairs(black_box(&fk), &ex, &mut s)))
    });
    robot.forward_kinematics(&free, &mut fk).unwrap();
    c.bench_function("clearance_free_state", |b| {
        b.iter(|| black_box(model.clearance(black_box(&fk), &ex, &mut s)))
    });
}

criterion_group!(benches, kinematics, collision);
criterion_main!(benches);
