//! `fold-plan garment ...`: JSON objects, CSV columns, exit codes.

use std::process::Command;

fn run(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_fold-plan"))
        .args(args)
        .output()
        .expect("binary runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn json(s: &str) -> serde_json::Value {
    serde_json::from_str(s.trim()).unwrap_or_else(|e| panic!("not one JSON object ({e}): {s}"))
}

#[test]
fn garment_cli_hm_and_eta_round_trip() {
    let (code, out, err) = run(&[
        "garment",
        "hm",
        "--eta",
        "5.8e4",
        "--length",
        "0.59",
        "--thickness",
        "0.001",
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    for k in ["eta", "length", "thickness", "h_m"] {
        assert!(v[k].is_number(), "missing {k}: {v}");
    }
    let h = v["h_m"].as_f64().unwrap().to_string();
    let (code, out, err) = run(&["garment", "eta", "--hm", &h, "--length", "0.59", "--json"]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    assert!(
        (v["eta"].as_f64().unwrap() / 5.8e4 - 1.0).abs() < 1e-6,
        "{v}"
    );
    assert!(v["h_m"].is_number());
}

#[test]
fn garment_cli_path_json_and_csv() {
    let dir = std::env::temp_dir().join(format!("garment-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let csv = dir.join("p.csv");
    let (code, out, err) = run(&[
        "garment",
        "path",
        "--model",
        "physics",
        "--eta",
        "5.8e4",
        "--length",
        "0.59",
        "--states",
        "30",
        "--json",
        "--csv",
        csv.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v = json(&out);
    assert_eq!(v["model"], "physics");
    assert_eq!(v["eta"].as_f64(), Some(5.8e4));
    assert!(v["solve_seconds"].as_f64().unwrap() >= 0.0);
    let st = v["states"].as_array().unwrap();
    assert_eq!(st.len(), 30);
    for k in ["p", "x", "z", "angle"] {
        assert!(st[5][k].is_number());
    }
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("p,x,z,angle\n") && text.lines().count() == 31);
    let (code, out, _) = run(&[
        "garment", "path", "--model", "circular", "--length", "0.59", "--states", "3", "--json",
    ]);
    assert_eq!(code, 0);
    assert!(json(&out)["eta"].is_null());
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn garment_cli_bad_input_exit_codes() {
    let (code, _, err) = run(&["garment", "hm", "--eta=-1"]);
    assert_eq!(code, 2);
    assert!(err.contains("eta") && err.contains("-1"), "{err}");
    let (code, _, err) = run(&["garment", "hm", "--eta", "1e4", "--length", "0"]);
    assert_eq!(code, 2);
    assert!(err.contains("length"), "{err}");
    let (code, _, err) = run(&["garment", "design", "--eta-range", "5e4-2e5"]);
    assert_eq!(code, 2);
    assert!(err.contains("lo:hi"), "{err}");
    let (code, _, _) = run(&["garment", "path", "--model", "physics", "--length", "0.59"]);
    assert_eq!(code, 2);
}

/// `garment branch`: a snapping pair names its limit point and writes the branch past it;
/// a material outside the model's range is bad input naming the flag.
#[test]
fn garment_cli_branch() {
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("branch.csv");
    let svg = dir.path().join("branch.svg");
    let shapes = dir.path().join("snap.svg");
    let (code, out, err) = run(&[
        "garment",
        "branch",
        "--eta-t",
        "4.95e4",
        "--eta-m",
        "5e4",
        "--csv",
        csv.to_str().unwrap(),
        "--svg",
        svg.to_str().unwrap(),
        "--shapes",
        shapes.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("limit point at p = 0.58"), "{out}");
    let picture = std::fs::read_to_string(&shapes).unwrap();
    assert!(picture.contains("at the limit point") && picture.contains("where it lands"));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("p,touchdown,gap,beyond,landed"));
    let rows: Vec<&str> = lines.collect();
    let beyond: Vec<f64> = rows
        .iter()
        .filter(|l| l.ends_with(",true,false"))
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert!(beyond.len() > 10, "{text}");
    // Past the limit point p goes back.
    assert!(beyond.last().unwrap() < &beyond[0], "{beyond:?}");
    // The last row is the landed state, at the limit point's p, on the lower layer.
    let last: Vec<&str> = rows.last().unwrap().split(',').collect();
    assert_eq!(&last[2..], ["0", "false", "true"], "{text}");
    assert!(out.contains("it lands on the lower layer"), "{out}");
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    // A pair that does not snap has no snap to draw: exit 1, and nothing is written.
    let other = dir.path().join("other.csv");
    let (code, _, err) = run(&[
        "garment",
        "branch",
        "--eta-t",
        "1e3",
        "--eta-m",
        "1e3",
        "--csv",
        other.to_str().unwrap(),
        "--shapes",
        dir.path().join("none.svg").to_str().unwrap(),
    ]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("does not snap") && !other.exists(), "{err}");
    let (code, _, err) = run(&["garment", "branch", "--eta-t", "5e4", "--eta-m", "1e12"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("--eta-m"), "{err}");
}
