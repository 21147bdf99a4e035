//! `--html`: the 3D viewer page. The page is self-contained (it names nothing outside
//! itself), its scene follows the plan file written in the same run, and the garment it
//! draws, from the garment model, meets the grippers, from the robot's kinematics, along
//! the fold. The page in a real browser is tests/browser/test_viewer.py.

mod common;

use common::{run_fold_plan, tmp};
use nalgebra::{Isometry3, Point3, Quaternion, Translation3, UnitQuaternion, Vector3};
use serde_json::Value;

/// The scene JSON of a page, and the page.
fn scene_of(page: &str) -> Value {
    let open = "<script type=\"application/json\" id=\"fold-plan-scene\">";
    assert_eq!(page.matches(open).count(), 1);
    let start = page.find(open).unwrap() + open.len();
    let len = page[start..].find("</script>").unwrap();
    serde_json::from_str(&page[start..start + len]).expect("the scene is JSON")
}

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

fn plan_and_page(args: &[&str], name: &str) -> (Value, String) {
    let (json, html) = (tmp(&format!("{name}.json")), tmp(&format!("{name}.html")));
    let (code, out, err) = run_fold_plan(
        &[
            args,
            &[
                "--out",
                json.to_str().unwrap(),
                "--html",
                html.to_str().unwrap(),
                "--quiet",
            ],
        ]
        .concat(),
    );
    assert_eq!(code, 0, "{out} {err}");
    let plan: Value = serde_json::from_str(&std::fs::read_to_string(json).unwrap()).unwrap();
    (plan, std::fs::read_to_string(html).unwrap())
}

#[test]
fn the_page_is_self_contained_and_follows_the_plan() {
    let (plan, page) = plan_and_page(
        &[
            "--robot",
            "robots/clopema.urdf",
            "--fold",
            "x_f=0.4",
            "--seed",
            "2",
        ],
        "viewer-towel",
    );
    // Nothing fetched: no external scripts, styles, links or addresses (the one address
    // in the page is the XHTML namespace name inside three.js, which is never fetched).
    for bad in [
        "<link",
        " src=",
        "@import",
        "url(",
        "fetch(",
        "XMLHttpRequest(",
    ] {
        assert!(!page.contains(bad), "the page contains {bad}");
    }
    let mut at = 0;
    while let Some(i) = page[at..]
        .find("http:")
        .or_else(|| page[at..].find("https:"))
    {
        let rest = &page[at + i..];
        assert!(
            rest.starts_with("http://www.w3.org/1999/xhtml"),
            "an address in the page: {}",
            &rest[..rest.len().min(60)]
        );
        at += i + 4;
    }
    assert!(
        page.contains("The MIT License"),
        "three.js's licence is in the page"
    );

    let scene = scene_of(&page);
    let states = plan["states"].as_array().unwrap();
    let times = scene["times"].as_array().unwrap();
    assert_eq!(times.len(), states.len());
    for (t, s) in times.iter().zip(states) {
        assert_eq!(f(t), f(&s["t"]));
    }
    // The steps as state ranges, in the plan's order.
    let mut k = 0;
    for span in scene["steps"].as_array().unwrap() {
        let (from, to) = (
            span["from"].as_u64().unwrap() as usize,
            span["to"].as_u64().unwrap() as usize,
        );
        assert_eq!(from, k);
        assert!(states[from..to].iter().all(|s| s["step"] == span["name"]));
        k = to;
    }
    assert_eq!(k, states.len());
    // Every collision element of the URDF is drawn (CloPeMa: 17), on a named link, and
    // the table.
    assert_eq!(scene["bodies"].as_array().unwrap().len(), 17);
    assert_eq!(scene["env"][0]["name"], "table");
    let n_links = scene["links"].as_array().unwrap().len();
    assert_eq!(scene["poses"][0].as_array().unwrap().len(), 7 * n_links);

    // The garment from the physics model meets the grippers along the fold: each tool
    // centre point (robot kinematics) is within the grasp depth (2 cm) and a centimetre of
    // the drawn held edge (the garment model's equilibrium nearest the path), which runs
    // across the garment's width.
    let g = &scene["garment"];
    assert_eq!(g["shape"], "equilibrium");
    let ff: Vec<f64> = g["fold_frame"].as_array().unwrap().iter().map(f).collect();
    let fold_frame = Isometry3::from_parts(
        Translation3::new(ff[0], ff[1], ff[2]),
        UnitQuaternion::from_quaternion(Quaternion::new(ff[6], ff[3], ff[4], ff[5])),
    );
    let half_width = f(&g["width"]) / 2.0;
    let n = g["points"].as_u64().unwrap() as usize;
    let nf = g["fixed_points"].as_u64().unwrap() as usize;
    let mut worst: f64 = 0.0;
    for (i, s) in states.iter().enumerate() {
        let frame: Vec<f64> = g["frames"][i].as_array().unwrap().iter().map(f).collect();
        assert_eq!(frame.len(), 2 * n);
        // The fixed part stays on the table from the far end (x = 0.295 m, half the
        // towel's 0.59 m) to 5 cm before the folding line, within the garment's
        // thickness; nearer the line it rises into the fold's loop (the material middle
        // is in the loop), never above the loop height.
        assert!(
            (frame[0] - 0.295).abs() < 2e-3,
            "state {i}: far end at {}",
            frame[0]
        );
        for k in 0..nf {
            let (x, z) = (frame[2 * k], frame[2 * k + 1]);
            let bound = if x >= 0.05 { 2e-3 } else { 0.05 };
            assert!(
                z.abs() < bound,
                "state {i}: the fixed part at x = {x} is {z} m up"
            );
        }
        if s["step"] != "fold" {
            continue;
        }
        let (x, z) = (frame[2 * n - 2], frame[2 * n - 1]);
        for gr in scene["grippers"].as_array().unwrap() {
            let tcp: Vec<f64> = gr["path"][i].as_array().unwrap().iter().map(f).collect();
            let local = fold_frame.inverse() * Point3::new(tcp[0], tcp[1], tcp[2]);
            let y = local.y.clamp(-half_width, half_width);
            let d = (local.coords - Vector3::new(x, y, z)).norm();
            worst = worst.max(d);
        }
    }
    assert!(
        worst < 0.03,
        "a gripper is {worst:.3} m from the garment's held edge"
    );
    // At the end the held half lies folded on the fixed half.
    let last: Vec<f64> = g["frames"][states.len() - 1]
        .as_array()
        .unwrap()
        .iter()
        .map(f)
        .collect();
    let (xe, ze) = (last[2 * n - 2], last[2 * n - 1]);
    assert!(
        xe > 0.25 && ze < 0.01,
        "edge at ({xe}, {ze}) after the fold"
    );
}

#[test]
fn a_one_gripper_chord_page_and_a_refused_output() {
    let (_, page) = plan_and_page(&common::DENIM, "viewer-denim");
    let scene = scene_of(&page);
    assert_eq!(scene["grippers"].as_array().unwrap().len(), 1);
    let g = &scene["garment"];
    assert_eq!(g["shape"], "chord");
    // On the circular path the chord from the folding line to the edge is the moving
    // length at every state (half the strip's 0.525 m).
    let n = g["points"].as_u64().unwrap() as usize;
    let l = 0.2625;
    for frame in g["frames"].as_array().unwrap() {
        let v: Vec<f64> = frame.as_array().unwrap().iter().map(f).collect();
        let (x, z) = (v[2 * n - 2], v[2 * n - 1]);
        assert!(
            ((x * x + z * z).sqrt() - l).abs() < 1e-4,
            "chord {}",
            (x * x + z * z).sqrt()
        );
    }
    // The viewer never replaces an input.
    let before = std::fs::read("robots/clopema.urdf").unwrap();
    let (code, _, err) =
        run_fold_plan(&[&common::DENIM[..], &["--html", "robots/clopema.urdf"]].concat());
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--html"), "{err}");
    assert_eq!(std::fs::read("robots/clopema.urdf").unwrap(), before);
}
