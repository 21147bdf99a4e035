//! Collision verdicts on known poses of CloPeMa, adjacency, exceptions, segments and
//! clearance (against a brute-force distance over all pairs).

mod common;

use fold_plan::collision::{AllowedPairs, CollisionModel, EnvObject, Exceptions, SegmentCheck};
use fold_plan::robot::Srdf;
use fold_plan::robot::{FkData, Robot};

/// The folding table of the default towel problem (ROBOT-DATA.md): top at z = 0.777,
/// near edge 0.75 m in front of the torso axis (towards -y), 2.4 m along x, 0.9 m deep.
fn table() -> EnvObject {
    EnvObject::table("table", 0.0, -1.2, 0.777, 2.4, 0.9, 0.0).unwrap()
}

fn setup() -> (Robot, CollisionModel) {
    let robot = common::clopema();
    let allowed = AllowedPairs::from_srdf(&common::clopema_srdf(&robot), &robot);
    let model = CollisionModel::new(&robot, &allowed, vec![table()]).unwrap();
    (robot, model)
}

fn pairs_at(
    robot: &Robot,
    model: &CollisionModel,
    q: &[f64],
    ex: &Exceptions,
) -> Vec<(String, String)> {
    let mut fk = FkData::new(robot);
    robot.forward_kinematics(q, &mut fk).unwrap();
    model.colliding_pairs(&fk, ex, &mut model.scratch())
}

fn has(pairs: &[(String, String)], a: &str, b: &str) -> bool {
    pairs
        .iter()
        .any(|(x, y)| (x == a && y == b) || (x == b && y == a))
}

/// The states of straight walks between consecutive `ends`, in `steps` parts each, for
/// each count of `counts` in turn: (walk index, step index, fraction, state).
fn walks<'a>(
    ends: &'a [Vec<f64>],
    counts: &'a [usize],
) -> impl Iterator<Item = (usize, usize, f64, Vec<f64>)> + 'a {
    counts
        .iter()
        .flat_map(move |&n| ends.windows(2).map(move |p| (n, p)))
        .enumerate()
        .flat_map(|(w, (steps, pair))| {
            (0..=steps).map(move |k| {
                let t = k as f64 / steps as f64;
                let q = pair[0]
                    .iter()
                    .zip(&pair[1])
                    .map(|(a, b)| a + t * (b - a))
                    .collect();
                (w, k, t, q)
            })
        })
}

#[test]
fn all_zero_pose_is_free() {
    let (robot, model) = setup();
    let q = vec![0.0; 13];
    assert!(pairs_at(&robot, &model, &q, &Exceptions::none()).is_empty());
    let mut fk = FkData::new(&robot);
    robot.forward_kinematics(&q, &mut fk).unwrap();
    assert!(model.is_free(&fk, &Exceptions::none(), &mut model.scratch()));
}

// Known colliding poses (found by a seeded search for configurations in which exactly
// this pair overlaps; the verdict is what is tested, with the pair named).
const FOREARM_INTO_PEDESTAL: [f64; 13] = [
    0.0, -0.7, 1.3, -1.0, -0.6, -0.7, 1.0, 1.4, -0.4, 0.5, -0.1, 0.4, 0.4,
];
const GRIPPER_THROUGH_TABLE: [f64; 13] = [
    0.0, 0.4, 1.4, 0.5, -1.2, 0.9, 0.9, 1.3, -0.8, -1.3, 0.5, 0.9, 0.7,
];
const FOREARMS_CROSSED: [f64; 13] = [
    0.0, 1.2, 0.6, 0.4, 0.1, -0.4, -0.6, -0.7, -0.5, -0.1, 0.1, 1.5, 1.1,
];

#[test]
fn forearm_into_pedestal_is_reported() {
    let (robot, model) = setup();
    let p = pairs_at(&robot, &model, &FOREARM_INTO_PEDESTAL, &Exceptions::none());
    assert!(has(&p, "r750_base", "r1_link_5"), "{p:?}");
}

#[test]
fn gripper_through_table_is_reported_unless_excepted() {
    let (robot, model) = setup();
    let p = pairs_at(&robot, &model, &GRIPPER_THROUGH_TABLE, &Exceptions::none());
    assert!(has(&p, "r1_gripper", "table"), "{p:?}");
    // The grasp step lets the finger touch the table: the same state is then free.
    let ex = Exceptions::none()
        .allow(&model, "r1_gripper", "table")
        .unwrap();
    let p = pairs_at(&robot, &model, &GRIPPER_THROUGH_TABLE, &ex);
    assert!(!has(&p, "r1_gripper", "table"), "{p:?}");
    // ... but only that pair: the other gripper is not excepted.
    let ex2 = Exceptions::none()
        .allow(&model, "r2_gripper", "table")
        .unwrap();
    let p = pairs_at(&robot, &model, &GRIPPER_THROUGH_TABLE, &ex2);
    assert!(has(&p, "r1_gripper", "table"), "{p:?}");
}

#[test]
fn crossed_forearms_are_reported() {
    let (robot, model) = setup();
    let p = pairs_at(&robot, &model, &FOREARMS_CROSSED, &Exceptions::none());
    assert!(has(&p, "r1_link_5", "r2_link_5"), "{p:?}");
}

#[test]
fn adjacent_links_never_count() {
    let (robot, model) = setup();
    let mut fk = FkData::new(&robot);
    let mut s = model.scratch();
    let mut colliding = 0;
    for q in common::random_configs(&robot, 3000, 21) {
        robot.forward_kinematics(&q, &mut fk).unwrap();
        let pairs = model.colliding_pairs(&fk, &Exceptions::none(), &mut s);
        colliding += !pairs.is_empty() as usize;
        for (a, b) in &pairs {
            let (Ok(fa), Ok(fb)) = (robot.frame(a), robot.frame(b)) else {
                continue;
            };
            assert!(
                !robot.are_adjacent(fa.0, fb.0),
                "adjacent pair reported: {a} {b}"
            );
        }
        // is_free agrees with the full report.
        assert_eq!(
            model.is_free(&fk, &Exceptions::none(), &mut s),
            pairs.is_empty()
        );
    }
    assert!(colliding > 100, "random states do collide ({colliding})");
    // Parent-child and gripper-wrist pairs are allowed.
    let id = |n: &str| robot.frame(n).unwrap().0;
    assert!(model.is_allowed(id("r1_link_5"), id("r1_link_6")));
    assert!(model.is_allowed(id("r1_link_6"), id("r1_gripper")));
    assert!(!model.is_allowed(id("r1_link_4"), id("r1_link_6")));
}

#[test]
fn srdf_errors_name_file_line_and_element() {
    let robot = common::clopema();
    let err = |text: &str| {
        Srdf::from_str(text, "f.srdf", &robot)
            .unwrap_err()
            .to_string()
    };
    let e = err("<robot name=\"c\">\n  <disable_collisions link1=\"r1_link_1\" link2=\"nope\" reason=\"x\"/>\n</robot>");
    assert!(
        e.contains("f.srdf") && e.contains("line 2") && e.contains("'nope'"),
        "{e}"
    );
    let e = err("<robot name=\"c\"><group name=\"a\"><chain base_link=\"r1_ee\" tip_link=\"r1_link_1\"/></group></robot>");
    assert!(e.contains("not an ancestor"), "{e}");
    let e = err("<robot name=\"c\"><group name=\"a\"><group name=\"a\"/></group></robot>");
    assert!(e.contains("contains itself"), "{e}");
    let e = err("<robot name=\"c\"><group name=\"a\"><joint name=\"r1_joint_s\"/></group><group_state name=\"h\" group=\"a\"><joint name=\"r1_joint_s\" value=\"9\"/></group_state></robot>");
    assert!(e.contains("outside its URDF limits"), "{e}");
    let e = err("<robot name=\"c\"><group name=\"a\"><joint name=\"r1_joint_s\"/></group><group_state name=\"h\" group=\"a\"><joint name=\"r2_joint_s\" value=\"0\"/></group_state></robot>");
    assert!(e.contains("not in group 'a'"), "{e}");
    let e = err("<robot name=\"c\"><bogus/></robot>");
    assert!(e.contains("unknown element 'bogus'"), "{e}");
    let e = err("<robot name=\"c\"><disable_collisions");
    assert!(e.contains("not valid XML"), "{e}");
    // A disabled pair is then never reported.
    let ok = Srdf::from_str(
        "<robot name=\"c\"><disable_collisions link1=\"r750_base\" link2=\"r1_link_5\" reason=\"test\"/></robot>",
        "f.srdf",
        &robot,
    )
    .unwrap();
    let model =
        CollisionModel::new(&robot, &AllowedPairs::from_srdf(&ok, &robot), vec![table()]).unwrap();
    let p = pairs_at(&robot, &model, &FOREARM_INTO_PEDESTAL, &Exceptions::none());
    assert!(!has(&p, "r750_base", "r1_link_5"), "{p:?}");
    // MoveIt 1.1 rules: a default-disabled link touches nothing but what is re-enabled.
    let d = Srdf::from_str(
        "<robot name=\"c\"><disable_default_collisions link=\"r1_link_5\"/><enable_collisions link1=\"r1_link_5\" link2=\"r750_base\" reason=\"t\"/></robot>",
        "f.srdf",
        &robot,
    )
    .unwrap();
    let model =
        CollisionModel::new(&robot, &AllowedPairs::from_srdf(&d, &robot), vec![table()]).unwrap();
    let id = |n: &str| robot.frame(n).unwrap().0;
    assert!(!model.is_allowed(id("r1_link_5"), id("r750_base")));
    assert!(model.is_allowed(id("r1_link_5"), id("r2_link_5")));
    assert!(!model.is_allowed(id("r1_link_4"), id("r2_link_5")));
}

#[test]
fn segment_check_finds_a_collision_between_free_endpoints() {
    let (robot, model) = setup();
    let mut fk = FkData::new(&robot);
    let mut s = model.scratch();
    let ex = Exceptions::none();
    // Zero (free) to the pedestal pose (colliding at the end).
    let zero = vec![0.0; 13];
    match model
        .check_segment(
            &robot,
            &zero,
            &FOREARM_INTO_PEDESTAL,
            0.01,
            &ex,
            &mut fk,
            &mut s,
        )
        .unwrap()
    {
        SegmentCheck::Collides { t, pairs } => {
            assert!(t > 0.0 && t <= 1.0);
            assert!(!pairs.is_empty());
        }
        other => panic!("expected a collision, got {other:?}"),
    }
    // Free endpoints and midpoint, colliding elsewhere: r1 swings its forearm down (U joint)
    // from a free raised pose to a free lowered pose through the folded-in collision with
    // its own base; found by scanning two-joint poses, the segment check must see it.
    let (l, u) = (
        robot.joint_index("r1_joint_l").unwrap(),
        robot.joint_index("r1_joint_u").unwrap(),
    );
    let mut found = None;
    'outer: for a in [-1.2, -0.8, -0.4, 0.4, 0.8, 1.2, 1.6, 2.0, 2.4] {
        for b in [-1.2, -0.6, 0.6, 1.2, 1.5] {
            for c in [-1.2, -0.6, 0.6, 1.2, 1.5] {
                let mut q0 = zero.clone();
                q0[l] = a;
                q0[u] = b;
                let mut q1 = q0.clone();
                q1[u] = c;
                let mid: Vec<f64> = q0.iter().zip(&q1).map(|(a, b)| 0.5 * (a + b)).collect();
                if !pairs_at(&robot, &model, &q0, &ex).is_empty()
                    || !pairs_at(&robot, &model, &q1, &ex).is_empty()
                    || !pairs_at(&robot, &model, &mid, &ex).is_empty()
                {
                    continue;
                }
                if let SegmentCheck::Collides { t, .. } = model
                    .check_segment(&robot, &q0, &q1, 0.01, &ex, &mut fk, &mut s)
                    .unwrap()
                {
                    found = Some((q0, q1, t));
                    break 'outer;
                }
            }
        }
    }
    let (q0, q1, t) = found.expect("a segment with free endpoints through a collision");
    assert!(t > 0.0 && t < 1.0, "t = {t}");
    // A coarse resolution (the ends and the midpoint, which every check looks at) misses
    // it: the resolution is what finds it.
    assert!(matches!(
        model
            .check_segment(&robot, &q0, &q1, 10.0, &ex, &mut fk, &mut s)
            .unwrap(),
        SegmentCheck::Free { states: 3 }
    ));
    let r = model
        .check_segment(&robot, &zero, &zero, 0.01, &ex, &mut fk, &mut s)
        .unwrap();
    assert_eq!(r, SegmentCheck::Free { states: 3 });
    // Resolution: states are no more than 0.01 rad apart.
    let mut q1 = zero.clone();
    q1[1] = 0.5;
    match model
        .check_segment(&robot, &zero, &q1, 0.01, &ex, &mut fk, &mut s)
        .unwrap()
    {
        SegmentCheck::Free { states } => assert_eq!(states, 51),
        other => panic!("{other:?}"),
    }
}

/// The boxes of the URDF rebuilt independently: (link, origin, cuboid).
fn urdf_boxes(robot: &Robot) -> Vec<(usize, nalgebra::Isometry3<f64>, parry3d_f64::shape::Cuboid)> {
    let mut boxes = Vec::new();
    for (l, link) in robot.links().iter().enumerate() {
        for c in &link.collision {
            if let fold_plan::robot::Geometry::Box { size } = c.geometry {
                boxes.push((
                    l,
                    c.origin,
                    parry3d_f64::shape::Cuboid::new((size / 2.0).into()),
                ));
            }
        }
    }
    boxes
}

/// Exact box-box distance by GJK closest points. (parry's `query::distance` for two
/// cuboids overestimates the gap in some poses, dimforge/parry#431: by as much as 9.5 cm
/// between the torso plate and a turret of this robot; see
/// `box_distance_matches_dense_surface_samples`.)
fn box_distance(
    pa: &nalgebra::Isometry3<f64>,
    a: &parry3d_f64::shape::Cuboid,
    pb: &nalgebra::Isometry3<f64>,
    b: &parry3d_f64::shape::Cuboid,
) -> f64 {
    use parry3d_f64::query::{closest_points, ClosestPoints};
    match closest_points(&(*pa).into(), a, &(*pb).into(), b, f64::INFINITY).unwrap() {
        ClosestPoints::WithinMargin(p, q) => (q - p).length(),
        _ => 0.0,
    }
}

#[test]
fn clearance_equals_brute_force_minimum() {
    use parry3d_f64::shape::Cuboid;
    let (robot, model) = setup();
    let mut fk = FkData::new(&robot);
    let mut s = model.scratch();
    // Independent brute force: boxes rebuilt from the URDF, every non-adjacent pair and
    // every link against the table, no pruning.
    let boxes = urdf_boxes(&robot);
    let table_box = Cuboid::new(nalgebra::Vector3::new(1.2, 0.45, 0.777 / 2.0).into());
    let table_pose = nalgebra::Isometry3::translation(0.0, -1.2, 0.777 / 2.0);
    let mut checked = 0;
    for q in common::random_configs(&robot, 300, 8) {
        robot.forward_kinematics(&q, &mut fk).unwrap();
        let c = model.clearance(&fk, &Exceptions::none(), &mut s);
        let mut best = f64::INFINITY;
        for (i, (la, pa, ba)) in boxes.iter().enumerate() {
            let wa = fk.poses[*la] * pa;
            best = best.min(box_distance(&wa, ba, &table_pose, &table_box));
            for (lb, pb, bb) in &boxes[i + 1..] {
                if model.is_allowed(*la, *lb) {
                    continue;
                }
                let wb = fk.poses[*lb] * pb;
                best = best.min(box_distance(&wa, ba, &wb, bb));
            }
        }
        assert!(
            (c.distance - best).abs() < 1e-9,
            "clearance {} vs brute force {best}",
            c.distance
        );
        let capped = model.clearance_within(&fk, &Exceptions::none(), &mut s, 0.05);
        assert!(
            (capped - best.min(0.05)).abs() < 1e-9,
            "capped {capped} vs {best}"
        );
        assert_eq!(
            c.distance == 0.0,
            !model.is_free(&fk, &Exceptions::none(), &mut s)
        );
        checked += (best > 0.0) as usize;
    }
    assert!(checked > 20);
}

/// The box-box distance the clearance rests on, against a third method: the exact
/// point-to-box distance from a dense grid of points on the other box's surface (an upper
/// bound that approaches the distance as the grid refines), for every non-adjacent pair
/// of the robot at seeded configurations.
#[test]
fn box_distance_matches_dense_surface_samples() {
    use parry3d_f64::query::PointQuery;
    let robot = common::clopema();
    let boxes = urdf_boxes(&robot);
    let mut fk = FkData::new(&robot);
    let n = 24;
    let mut compared = 0;
    // The table as one more box, placed in the root frame (link index usize::MAX).
    let table = (
        usize::MAX,
        nalgebra::Isometry3::translation(0.0, -1.2, 0.777 / 2.0),
        parry3d_f64::shape::Cuboid::new(nalgebra::Vector3::new(1.2, 0.45, 0.777 / 2.0).into()),
    );
    let world = |fk: &FkData, (l, p, _): &(usize, nalgebra::Isometry3<f64>, _)| {
        if *l == usize::MAX {
            *p
        } else {
            fk.poses[*l] * p
        }
    };
    let mut with_table = boxes.clone();
    with_table.push(table);
    for q in common::random_configs(&robot, 3, 21) {
        robot.forward_kinematics(&q, &mut fk).unwrap();
        for (i, a) in with_table.iter().enumerate() {
            for b in &with_table[i + 1..] {
                let ((la, _, ba), (lb, _, bb)) = (a, b);
                if *lb != usize::MAX && robot.are_adjacent(*la, *lb) {
                    continue;
                }
                let (wa, wb) = (world(&fk, a), world(&fk, b));
                let d = box_distance(&wa, ba, &wb, bb);
                if d <= 0.0 {
                    continue;
                }
                // Sample the smaller box's surface (the grid is finer there), measure to
                // the other box.
                let (wa, ba, wb, bb) = if bb.half_extents.length() > ba.half_extents.length() {
                    (wb, bb, wa, ba)
                } else {
                    (wa, ba, wb, bb)
                };
                let h = bb.half_extents;
                let mut sampled = f64::INFINITY;
                for ax in 0..3 {
                    for sign in [-1.0, 1.0] {
                        for u in 0..=n {
                            for v in 0..=n {
                                let mut t = [0.0; 3];
                                t[ax] = sign;
                                t[(ax + 1) % 3] = -1.0 + 2.0 * u as f64 / n as f64;
                                t[(ax + 2) % 3] = -1.0 + 2.0 * v as f64 / n as f64;
                                let local =
                                    nalgebra::Point3::new(t[0] * h.x, t[1] * h.y, t[2] * h.z);
                                let p = wb * local;
                                let pw = parry3d_f64::math::Vector::new(p.x, p.y, p.z);
                                sampled = sampled.min(ba.distance_to_point(&wa.into(), pw, true));
                            }
                        }
                    }
                }
                assert!(sampled >= d - 1e-9, "samples {sampled} below GJK {d}");
                assert!(sampled - d < 3e-3, "GJK {d} vs samples {sampled}");
                compared += 1;
            }
        }
    }
    assert!(compared > 30, "{compared} pairs compared");
}

/// The padded model keeps its promise against the clearance (GJK closest points, checked
/// above against a brute force): where the model padded by p is free, every pair that
/// counts is at least p apart; and every state with a clearance of p * sqrt(3) or more is
/// free in it (the bound of growing boxes by p / 2 on every side). A negative padding is
/// refused.
#[test]
fn padding_keeps_pairs_apart_by_at_least_the_padding() {
    let (robot, model) = setup();
    let mut fk = FkData::new(&robot);
    let mut s = model.scratch();
    let mut ps = model.scratch();
    let ex = Exceptions::none();
    let (mut flagged_free, mut free_kept) = (0, 0);
    for p in [0.01, 0.05] {
        let padded = model.padded(p).unwrap();
        for q in common::random_configs(&robot, 300, 21) {
            robot.forward_kinematics(&q, &mut fk).unwrap();
            let c = model.clearance(&fk, &ex, &mut s).distance;
            let free = padded.is_free(&fk, &ex, &mut ps);
            if free {
                assert!(c >= p, "padded free at clearance {c} < padding {p}");
                free_kept += 1;
            }
            if c >= p * 3f64.sqrt() {
                assert!(free, "clearance {c} >= sqrt(3) * {p}, yet padded not free");
            }
            if !free && model.is_free(&fk, &ex, &mut s) {
                flagged_free += 1;
            }
        }
    }
    // Both sides of the test happened: free states kept, and free states flagged.
    assert!(
        free_kept > 10 && flagged_free > 10,
        "{free_kept} {flagged_free}"
    );
    assert!(model.padded(-0.01).is_err());
    assert!(model.padded(f64::NAN).is_err());
    let zero = model.padded(0.0).unwrap();
    for q in common::random_configs(&robot, 50, 22) {
        robot.forward_kinematics(&q, &mut fk).unwrap();
        assert_eq!(
            zero.is_free(&fk, &ex, &mut ps),
            model.is_free(&fk, &ex, &mut s)
        );
    }
}

/// Issue 18: `is_free` keeps per-pair separation bounds in its scratch between queries.
/// Along segment walks between free and colliding states, with the exceptions changing and
/// another model (the padded one) using the same scratch in between, its verdicts equal a
/// fresh scratch's and the colliding pairs' (which keep no bounds).
#[test]
fn kept_bounds_do_not_change_verdicts() {
    let (robot, model) = setup();
    let padded = model.padded(0.02).unwrap();
    let ex_table = Exceptions::none()
        .allow(&model, "r1_gripper", "table")
        .unwrap();
    let mut ends = common::random_configs(&robot, 6, 21);
    ends.insert(1, FOREARM_INTO_PEDESTAL.to_vec());
    ends.insert(3, GRIPPER_THROUGH_TABLE.to_vec());
    ends.insert(5, FOREARMS_CROSSED.to_vec());
    let mut fk = FkData::new(&robot);
    let mut kept = model.scratch();
    let (mut free, mut hit, mut padded_hits) = (0, 0, 0);
    // Fine walks, and coarse ones in which the bodies move far between queries.
    for (w, k, t, q) in walks(&ends, &[400, 60, 15]) {
        robot.forward_kinematics(&q, &mut fk).unwrap();
        let ex = if (w + k / 50) % 2 == 0 {
            Exceptions::none()
        } else {
            ex_table.clone()
        };
        let verdict = model.is_free(&fk, &ex, &mut kept);
        assert_eq!(
            verdict,
            model.is_free(&fk, &ex, &mut model.scratch()),
            "segment {w}, t {t}"
        );
        assert_eq!(
            verdict,
            model
                .colliding_pairs(&fk, &ex, &mut model.scratch())
                .is_empty()
        );
        if verdict {
            free += 1;
        } else {
            hit += 1;
        }
        if k % 7 == 0 {
            let v = padded.is_free(&fk, &ex, &mut kept);
            assert_eq!(v, padded.is_free(&fk, &ex, &mut padded.scratch()));
            padded_hits += usize::from(!v);
        }
    }
    assert!(
        free > 500 && hit > 100,
        "{free} free and {hit} colliding states"
    );
    assert!(padded_hits > 0);
}

/// Issue 18: the nearest pair of the scratch's last query, measured first, changes no
/// witness: along walks between seeded states (fine ones, where the nearest pair mostly
/// stays, and coarse ones, where it changes), with exceptions switched on and off, and
/// with the padded model sharing the scratch, each witness equals a fresh scratch's. Two
/// tables at the same place make ties: where the first is excepted for the gripper, the
/// second is its nearest object; once the exception goes, both are at the same distance
/// and the first in the order of the pairs (the first table) is the one reported.
#[test]
fn nearest_pair_first_changes_no_witness() {
    let robot = common::clopema();
    let allowed = AllowedPairs::from_srdf(&common::clopema_srdf(&robot), &robot);
    let twin = EnvObject::table("table2", 0.0, -1.2, 0.777, 2.4, 0.9, 0.0).unwrap();
    let model = CollisionModel::new(&robot, &allowed, vec![table(), twin]).unwrap();
    let padded = model.padded(0.02).unwrap();
    let ex_table = Exceptions::none()
        .allow(&model, "r1_gripper", "table")
        .unwrap();
    let mut ends = common::random_configs(&robot, 6, 23);
    ends.insert(1, GRIPPER_THROUGH_TABLE.to_vec());
    ends.insert(3, FOREARMS_CROSSED.to_vec());
    ends.insert(4, vec![0.0; robot.dof()]);
    let mut fk = FkData::new(&robot);
    let mut kept = model.scratch();
    let (mut witnesses, mut changes, mut table2) = (0, 0, 0);
    let mut last = None;
    for (w, k, t, q) in walks(&ends, &[300, 40, 8]) {
        robot.forward_kinematics(&q, &mut fk).unwrap();
        let excepted = (w + k / 5) % 2 == 1;
        let ex = if excepted {
            ex_table.clone()
        } else {
            Exceptions::none()
        };
        let got = model.nearest_points(&fk, &ex, &mut kept, 0.3);
        let want = model.nearest_points(&fk, &ex, &mut model.scratch(), 0.3);
        assert_eq!(got, want, "walk {w}, t {t}");
        witnesses += usize::from(got.is_some());
        let c = model.clearance(&fk, &ex, &mut kept);
        assert_eq!(
            c,
            model.clearance(&fk, &ex, &mut model.scratch()),
            "walk {w}, t {t}"
        );
        changes += usize::from(last.as_ref().is_some_and(|l| *l != c.between));
        table2 += usize::from(c.between.1 == "table2");
        assert!(
            excepted || c.between.1 != "table2",
            "walk {w}, t {t}: a tie with the first table goes to it"
        );
        last = Some(c.between);
        if k % 9 == 0 {
            let got = padded.nearest_points(&fk, &ex, &mut kept, 0.3);
            let want = padded.nearest_points(&fk, &ex, &mut padded.scratch(), 0.3);
            assert_eq!(got, want, "padded, walk {w}, t {t}");
        }
    }
    assert!(
        witnesses > 1000 && changes > 50 && table2 > 10,
        "{witnesses} witnesses, {changes} changes of the nearest pair, {table2} at table2"
    );
}
