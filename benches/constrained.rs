//! Criterion micro-benchmarks: projection and one atlas-connect query per problem.
use criterion::{criterion_group, criterion_main, Criterion};
use fold_plan::manifold::{project, ProjectOptions, ProjectScratch};
use fold_plan::peer;
use fold_plan::planner::{PlannerKind, PlannerOptions};

fn bench(c: &mut Criterion) {
    let p = peer::problem("parallel").unwrap();
    let sys = p.space.system();
    let mut s = ProjectScratch::for_constraint(&sys);
    let opts = ProjectOptions::default();
    c.bench_function("project parallel 1e-2 perturbation", |b| {
        b.iter(|| {
            let mut x: Vec<f64> = p
                .start
                .iter()
                .enumerate()
                .map(|(i, v)| v + 1e-2 * ((i % 3) as f64 - 1.0))
                .collect();
            project(&sys, &mut x, &opts, &mut s)
        })
    });
    for name in ["sphere", "kinematic", "implicitchain", "parallel"] {
        let p = peer::problem(name).unwrap();
        let goal = p.goal();
        let mut seed = 0;
        c.bench_function(&format!("atlas-connect {name}"), |b| {
            b.iter(|| {
                seed += 1;
                let o = PlannerOptions {
                    seed,
                    ..Default::default()
                };
                PlannerKind::AtlasConnect
                    .plan(&p.space, &p.start, &goal, &o)
                    .is_ok()
            })
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = bench
}
criterion_main!(benches);
