//! Arm IK micro-benchmarks on robots/clopema.urdf (docs/planner.md, "IK baseline").
//!
//! cargo bench --bench ik

use criterion::{criterion_group, criterion_main, Criterion};
use fold_plan::robot::ik::{solve_arm_ik_in, ArmChain, IkScratch, IkSolveOptions, IkStop};
use fold_plan::robot::Robot;
use std::hint::black_box;

fn setup() -> (Robot, ArmChain) {
    let dir = env!("CARGO_MANIFEST_DIR");
    let robot = Robot::from_urdf_file(format!("{dir}/robots/clopema.urdf")).unwrap();
    let torso = robot.joint_index("ext_axis").unwrap();
    let arm = ArmChain::new(&robot, robot.frame("r1_ee").unwrap(), &[torso]).unwrap();
    (robot, arm)
}

fn ik(c: &mut Criterion) {
    let (robot, arm) = setup();
    let opts = IkSolveOptions::default();
    let mut s = IkScratch::new(&robot);
    let q_ref = [
        0.3, 1.54, -0.35, 0.28, -1.09, 0.89, -1.45, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0,
    ];
    let target = robot.frame_pose(&q_ref, arm.frame()).unwrap();
    // Warm start, as along a discretised path: every arm joint 0.02 rad off.
    let mut warm = q_ref;
    for &j in arm.joints() {
        warm[j] += 0.02;
    }
    let mut q = warm.to_vec();
    c.bench_function("arm_ik_warm_start_0.02rad", |b| {
        b.iter(|| {
            q.copy_from_slice(&warm);
            let stop = solve_arm_ik_in(&robot, &arm, black_box(&target), &mut q, &opts, &mut s);
            assert_eq!(stop, IkStop::Converged);
        })
    });
    // Cold start from a far seed (all arm joints 0.6 rad off).
    let mut cold = q_ref;
    for &j in arm.joints() {
        cold[j] -= 0.6;
    }
    c.bench_function("arm_ik_cold_start_0.6rad", |b| {
        b.iter(|| {
            q.copy_from_slice(&cold);
            black_box(solve_arm_ik_in(
                &robot,
                &arm,
                black_box(&target),
                &mut q,
                &opts,
                &mut s,
            ))
        })
    });
}

criterion_group!(benches, ik);
criterion_main!(benches);
