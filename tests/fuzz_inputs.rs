//! Fuzzing of every input fold-plan reads (issue 14): arbitrary and mutated problem TOML,
//! URDF, SRDF, `--fold` specs and plan JSON, fed to the parsers and validators in-process
//! (thousands of cases) and to the binary (a thousand runs). Properties: no panic, no
//! hang; an accepted problem has only finite floats and reads back from its own TOML; bad
//! input makes the binary exit 2 with a message (`fold-plan: ...`, clap's `error: ...`)
//! and write nothing. Bad means refused in-process, apart from the run: by
//! `FoldSpec::from_toml_str` (parse and validate) or `Robot::from_urdf_str`; for a plan, not
//! of the plan file's shape, schema or version, or echoing a problem that does not
//! validate; for `--fold`, by [`fold_spec_valid`] (the documented syntax and ranges). Bad
//! input runs the main job with `--out`; good input a command that reads the same files and
//! plans nothing (`task --tries 1`, `verify`): exit 0, 1 or 2, no panic. Either way the
//! run's folder holds nothing new afterwards.
//!
//! CI runs the counts below, seed 14 (`PROPTEST_RNG_SEED` overrides), and writes no
//! `proptest-regressions` file. `FOLD_PLAN_FUZZ_CASES=N` multiplies every count by N;
//! `PROPTEST_CASES` sets every count outright. A failure prints its minimal input with the
//! edits that made it: make it a named test.

mod common;

use std::ffi::OsStr;
use std::sync::OnceLock;
use std::time::Duration;

use fold_plan::fold::PlanState;
use fold_plan::robot::{FkData, Robot, Srdf};
use fold_plan::task::FoldSpec;
use proptest::prelude::*;
use proptest::sample::{select, Index};
use proptest::test_runner::{Config, RngSeed, TestCaseError};

type Check = Result<(), TestCaseError>;

/// The seed of a CI run (the number), unless `PROPTEST_RNG_SEED` is set.
const SEED: u64 = 14;

/// The config of a property that runs `ci_cases` cases in CI (see the file's comment).
fn config(ci_cases: u32) -> Config {
    let env = Config::default(); // proptest's PROPTEST_* variables applied
    let times = std::env::var("FOLD_PLAN_FUZZ_CASES").ok();
    let times: u32 = times.map_or(1, |v| v.trim().parse().expect("FOLD_PLAN_FUZZ_CASES=N"));
    let cases = std::env::var_os("PROPTEST_CASES").map_or(ci_cases * times, |_| env.cases);
    let fixed = Some(env.rng_seed).filter(|s| *s != RngSeed::Random);
    Config {
        cases,
        failure_persistence: None,
        rng_seed: fixed.unwrap_or(RngSeed::Fixed(SEED)),
        // A binary run per shrinking step: bounded, and still a readable input.
        max_shrink_iters: env.max_shrink_iters.min(1_000),
        ..env
    }
}

/// Fails the case with a formatted message unless the condition holds:
/// `ensure!(ok; "format", args)` (the `;` keeps rustfmt from spreading it over lines).
macro_rules! ensure {
    ($ok:expr; $($msg:tt)+) => {
        if !$ok {
            return Err(TestCaseError::fail(format!($($msg)+)));
        }
    };
}

// ---------------------------------------------------------------------------------------
// Text mutations, line- and token-based, for TOML, XML and JSON.

const TOWEL: &str = include_str!("../problems/towel.toml");
const DENIM: &str = include_str!("../problems/denim-strip.toml");
const PROBLEMS: [(&str, &str); 2] = [("towel.toml", TOWEL), ("denim-strip.toml", DENIM)];
const URDF_TEXT: &str = include_str!("../robots/clopema.urdf");
const SRDF_TEXT: &str = include_str!("../robots/clopema.srdf");

#[derive(Debug, Clone, Copy, PartialEq)]
enum Syntax {
    Toml,
    Xml,
    /// Pretty-printed, one scalar or element a line, as `fold-plan --out` writes plans.
    Json,
}

/// What an edit works on: a line, a block (a TOML table with its keys, an XML element),
/// a number, a value (TOML: after `=`; XML: inside an attribute's quotes) or a closing
/// mark (TOML: a `]`; XML: a closing tag, or the `/` of `/>`).
#[derive(Debug, Clone, Copy)]
enum Spot {
    Line,
    Block,
    Number,
    Value,
    Close,
}

/// One change to a text; an `Index` picks among the candidates the text has.
#[derive(Debug, Clone)]
enum Edit {
    /// The picked spot becomes this text.
    Put(Spot, Index, String),
    /// The picked spot is repeated right after itself.
    Double(Spot, Index),
    /// The picked line and the next change places.
    SwapLines(Index),
    /// At a character boundary: this text is inserted, or (None) the text ends.
    Splice(Index, Option<String>),
}

/// Odd numbers: zeros, extremes, subnormals, non-finite, integers beyond i64, radix forms.
const ODD_NUMBERS: &str = "0|-0|-0.0|1e308|-1e308|1e309|1e-320|5e-324|nan|-nan|inf|-inf|+inf|\
    NaN|Infinity|99999999999999999999|9223372036854775807|-9223372036854775808|\
    18446744073709551615|1_000|0x7f|0b1|-1|1|2|2000|2001|3.141592653589794|-3.141592653589794|\
    1.5707963267948966|1e-4|0.5|1e8|1.0e-12|";
/// Values and snippets to insert, by syntax.
const TOML_VALUES: &str = "\"0.4\"|[1.0, 2.0, 3.0]|[0.0]|[]|[nan, nan]|[1e308, -1e308]|\
    [inf, 0.0]|true|\"\"|{}|{ x = 1 }|\"physics\"|\"linear\"|\"circular\"|\"helix\"|\"near\"|\
    \"far\"|\"middle\"|\"r1_ee\"|\"no_such_frame\"|\"ext_axis\"|\"r1_joint_s\"|\"r2_parked\"|\
    \"home\"|1979-05-27|'''x'''|\"\\u0000\"|[\"r1\", 2]|-1|1e400";
const XML_VALUES: &str = "|nan|-nan|inf|-inf|1e309|0 0|1 2 3 4|nan nan nan|0 0 0|\
    1e308 1e308 1e308|-1|0|revolute|continuous|prismatic|fixed|floating|planar|spherical|\
    base_link|r1_ee|r1_link_1|r2_link_1|ext_axis|r750|r1_joint_s|no_such_link|\
    package://none/x.stl|x.stl|&amp;|&bogus;|\u{1F600}";
const TOML_SNIPPETS: &str = "\n[table]\n|\n[[grippers]]\nname = \"r3\"\n|=|\"|[|]|\n|x = 1\n|#|\
    \\|\u{feff}|\0|\n[fold]\nx_f = 0.1\n|\nname = \"again\"\n|{";
const XML_SNIPPETS: &str = "<|>|</robot>|<joint name=\"j\" type=\"revolute\"/>|<!--|&|\"|\
    <link name=\"base_link\"/>|\0|<robot name=\"x\">|]]>|<?xml version=\"1.0\"?>|\
    <group name=\"g\"><joint name=\"nope\"/></group>";
const JSON_VALUES: &str = "null|true|\"nan\"|\"NaN\"|\"inf\"|\"\"|[]|{}|[1.0]|[[0.0]]|\"x_f\"|\
    4294967296|-0.0|\"fold\"|\"approach\"|\"fold-plan/plan\"|\"ext_axis\"|{\"x\": 1}";
const JSON_SNIPPETS: &str = "{|}|[|]|,|\"|:|\"x\": 1,|null,|\n";

/// One of the `|`-separated texts of `list`.
fn pool(list: &'static str) -> impl Strategy<Value = String> {
    select(list.split('|').map(String::from).collect::<Vec<_>>())
}

/// A number as text: odd ones, any f64 (Debug form), any i64, small ones.
fn number() -> impl Strategy<Value = String> {
    prop_oneof![
        3 => pool(ODD_NUMBERS),
        1 => any::<f64>().prop_map(|v| format!("{v:?}")),
        1 => any::<i64>().prop_map(|v| v.to_string()),
        2 => (-10.0..10.0f64).prop_map(|v| format!("{v}")),
    ]
}

fn edit(syntax: Syntax) -> impl Strategy<Value = Edit> {
    let (values, snippets) = match syntax {
        Syntax::Toml => (TOML_VALUES, TOML_SNIPPETS),
        Syntax::Xml => (XML_VALUES, XML_SNIPPETS),
        Syntax::Json => (JSON_VALUES, JSON_SNIPPETS),
    };
    let i = any::<Index>;
    let put = |spot| move |(i, s)| Edit::Put(spot, i, s);
    let snippet = prop_oneof![pool(snippets), "\\PC{0,8}"].prop_map(Some);
    prop_oneof![
        2 => i().prop_map(|i| Edit::Put(Spot::Line, i, String::new())),
        1 => i().prop_map(|i| Edit::Double(Spot::Line, i)),
        1 => i().prop_map(Edit::SwapLines),
        5 => (i(), number()).prop_map(put(Spot::Number)),
        3 => (i(), prop_oneof![pool(values), number()]).prop_map(put(Spot::Value)),
        1 => i().prop_map(|i| Edit::Put(Spot::Close, i, String::new())),
        1 => i().prop_map(|i| Edit::Double(Spot::Block, i)),
        1 => i().prop_map(|i| Edit::Splice(i, None)),
        1 => (i(), snippet).prop_map(|(i, s)| Edit::Splice(i, s)),
    ]
}

fn edits(syntax: Syntax) -> impl Strategy<Value = Vec<Edit>> {
    prop::collection::vec(edit(syntax), 1..4)
}

fn token_char(c: char) -> bool {
    c.is_ascii_alphanumeric() || matches!(c, '_' | '.' | '+' | '-')
}

/// The number tokens (that Rust reads as f64, `_` aside) within `text[start..end]`.
fn numbers_in(text: &str, (start, end): (usize, usize), out: &mut Vec<(usize, usize)>) {
    let s = &text[start..end];
    let mut i = 0;
    for (j, c) in s.char_indices().chain([(s.len(), ' ')]) {
        if !token_char(c) {
            if j > i && s[i..j].replace('_', "").parse::<f64>().is_ok() {
                out.push((start + i, start + j));
            }
            i = j + c.len_utf8();
        }
    }
}

/// (start, end) of each line, its newline included.
fn lines(text: &str) -> Vec<(usize, usize)> {
    let mut at = 0;
    text.split_inclusive('\n')
        .map(|l| {
            at += l.len();
            (at - l.len(), at)
        })
        .collect()
}

/// The values: TOML, after a line's first `=` up to a comment (outside strings); XML,
/// inside attribute quotes, outside comments; JSON, a line's scalar (after its key).
fn values(text: &str, syntax: Syntax) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    if syntax == Syntax::Xml {
        let mut i = 0;
        while let Some(k) = text[i..].find(['=', '<']) {
            let p = i + k;
            if text[p..].starts_with("<!--") {
                i = text[p..].find("-->").map_or(text.len(), |e| p + e + 3);
            } else if text[p..].starts_with("=\"") {
                let end = text[p + 2..].find('"').map_or(text.len(), |e| p + 2 + e);
                out.push((p + 2, end));
                i = (end + 1).min(text.len());
            } else {
                i = p + 1;
            }
        }
        return out;
    }
    for (a, b) in lines(text) {
        let line = text[a..b].trim_end_matches('\n');
        if syntax == Syntax::Json {
            let v = line.trim_end_matches(',');
            let key = v.find("\": ").map(|k| k + 3);
            let start = key.unwrap_or(v.len() - v.trim_start().len());
            let scalar = !v[start..].is_empty() && !v.ends_with(['{', '[', '}', ']']);
            out.extend(scalar.then_some((a + start, a + v.len())));
            continue;
        }
        let (mut in_str, mut eq, mut end) = (false, None, a + line.len());
        for (i, c) in line.char_indices() {
            match c {
                '"' => in_str = !in_str,
                '#' if !in_str => {
                    end = a + i;
                    break;
                }
                '=' if !in_str && eq.is_none() => eq = Some(a + i + 1),
                _ => {}
            }
        }
        out.extend(eq.filter(|&v| v <= end).map(|v| (v, end)));
    }
    out
}

/// The end of the line where the XML element starting at `a` ends.
fn element_end(text: &str, a: usize) -> usize {
    let t = text[a..].trim_start();
    let name: String = t[1..].chars().take_while(|c| token_char(*c)).collect();
    let tag_end = text[a..].find('>').map_or(text.len(), |e| a + e + 1);
    let close = text[a..]
        .find(&format!("</{name}>"))
        .map(|e| a + e + name.len() + 3);
    let end = close
        .filter(|_| !text[..tag_end].ends_with("/>"))
        .unwrap_or(tag_end);
    floor_line_end(text, end)
}

/// The candidates of `spot` in `text`.
fn spots(text: &str, syntax: Syntax, spot: Spot) -> Vec<(usize, usize)> {
    let lines = lines(text);
    let indent = |a: usize| text[a..].len() - text[a..].trim_start_matches(' ').len();
    let heads = lines.iter().copied().filter(|&(a, b)| {
        let t = text[a..b].trim();
        match syntax {
            Syntax::Toml => t.starts_with('['),
            Syntax::Xml => t.starts_with('<') && t[1..].starts_with(char::is_alphabetic),
            Syntax::Json => t.ends_with(['{', '[']),
        }
    });
    let mut out = Vec::new();
    match (spot, syntax) {
        (Spot::Line, _) => out = lines,
        (Spot::Block, Syntax::Toml) => {
            let starts: Vec<usize> = heads.map(|h| h.0).collect();
            let ends = starts.iter().skip(1).copied().chain([text.len()]);
            out = starts.iter().copied().zip(ends).collect();
        }
        (Spot::Block, Syntax::Xml) => out = heads.map(|(a, _)| (a, element_end(text, a))).collect(),
        (Spot::Block, Syntax::Json) => {
            for (a, _) in heads {
                // Up to the closing line of the same indentation.
                let closing = |&&(c, _): &&(usize, usize)| {
                    indent(c) == indent(a) && text[c + indent(c)..].starts_with([']', '}'])
                };
                let mut after = lines.iter().skip_while(|l| l.0 <= a);
                out.push((a, after.find(closing).map_or(text.len(), |l| l.1)));
            }
        }
        (Spot::Number, _) => {
            for v in values(text, syntax) {
                numbers_in(text, v, &mut out);
            }
        }
        (Spot::Value, _) => out = values(text, syntax),
        (Spot::Close, Syntax::Xml) => {
            for (p, _) in text.match_indices("</") {
                out.push((p, text[p..].find('>').map_or(text.len(), |e| p + e + 1)));
            }
            out.extend(text.match_indices("/>").map(|(p, _)| (p, p + 1)));
        }
        (Spot::Close, _) => out.extend(text.match_indices([']', '}']).map(|(p, _)| (p, p + 1))),
    }
    out
}

/// The end of the line `p` is on, its newline included.
fn floor_line_end(text: &str, p: usize) -> usize {
    text[p..].find('\n').map_or(text.len(), |e| p + e + 1)
}

fn floor_boundary(text: &str, mut p: usize) -> usize {
    p = p.min(text.len());
    while !text.is_char_boundary(p) {
        p -= 1;
    }
    p
}

fn show(s: &str) -> String {
    format!("{:?}", s.chars().take(60).collect::<String>())
}

/// Applies `edit` to `text`; returns what it did, for a failure's message.
fn apply_one(text: &mut String, edit: &Edit, syntax: Syntax) -> String {
    let (spot, i) = match edit {
        Edit::Put(spot, i, _) | Edit::Double(spot, i) => (*spot, i),
        Edit::SwapLines(i) => (Spot::Line, i),
        Edit::Splice(i, with) => {
            let p = floor_boundary(text, i.index(text.len() + 1));
            let (end, with) = with.as_deref().map_or((text.len(), ""), |s| (p, s));
            let log = format!("{} -> {} at byte {p}", show(&text[p..end]), show(with));
            text.replace_range(p..end, with);
            return log;
        }
    };
    let found = spots(text, syntax, spot);
    let Some(&(a, b)) = found.get(i.index(found.len().max(1))) else {
        return format!("no {spot:?}");
    };
    let (end, new) = match edit {
        Edit::Put(_, _, with) => (b, with.clone()),
        Edit::Double(..) => (b, text[a..b].repeat(2)),
        _ => {
            let c = floor_line_end(text, b);
            (c, format!("{}{}", &text[b..c], &text[a..b]))
        }
    };
    let log = format!("{spot:?} {} at {a} -> {}", show(&text[a..end]), show(&new));
    text.replace_range(a..end, &new);
    log
}

/// `base` with `edits` applied in turn, and a description of each.
fn mutate(base: &str, edits: &[Edit], syntax: Syntax) -> (String, String) {
    let mut text = base.to_string();
    let mut log = Vec::new();
    for e in edits {
        log.push(apply_one(&mut text, e, syntax));
    }
    (text, log.join("; "))
}

// ---------------------------------------------------------------------------------------
// In-process oracles.

/// Every float in `v`.
fn floats(v: &toml::Value, out: &mut Vec<f64>) {
    match v {
        toml::Value::Float(f) => out.push(*f),
        toml::Value::Array(a) => a.iter().for_each(|x| floats(x, out)),
        toml::Value::Table(t) => t.values().for_each(|x| floats(x, out)),
        _ => {}
    }
}

/// Parses a problem text: an error names its origin and says something; an accepted
/// problem validates again, has only finite floats and reads back from its own TOML.
/// Returns whether it was accepted.
fn check_problem(text: &str, origin: &str, what: &str) -> Result<bool, TestCaseError> {
    let spec = match FoldSpec::from_toml_str(text, origin) {
        Err(e) => {
            let m = e.to_string();
            ensure!(m.contains(origin) && m.len() > origin.len() + 16; "{what}: says nothing: {m}");
            return Ok(false);
        }
        Ok(spec) => spec,
    };
    let again = spec.validate();
    ensure!(again.is_ok(); "{what}: accepted, then refused: {again:?}");
    let mut all = Vec::new();
    let value = toml::Value::try_from(&spec).expect("a spec is TOML");
    floats(&value, &mut all);
    ensure!(all.iter().all(|v| v.is_finite()); "{what}: accepted with {all:?}: {spec:?}");
    let written = toml::to_string(&spec).expect("a valid spec writes as TOML");
    let back = FoldSpec::from_toml_str(&written, "round trip");
    ensure!(back.as_ref().ok() == Some(&spec); "{what}: read back as {back:?} from\n{written}");
    Ok(true)
}

/// CloPeMa as the tool loads it (with its joint limits), once.
fn clopema() -> &'static Robot {
    static ROBOT: OnceLock<Robot> = OnceLock::new();
    ROBOT.get_or_init(common::clopema)
}

/// Checks an SRDF read against `robot`: an error names the file; an accepted one names
/// only joints and links the robot has, and its queries do not panic.
fn check_srdf(text: &str, robot: &Robot, what: &str) -> Check {
    let srdf = match Srdf::from_str(text, "fuzz.srdf", robot) {
        Err(e) => {
            let m = e.to_string();
            ensure!(m.contains("fuzz.srdf"); "{what}: no file name: {m}");
            return Ok(());
        }
        Ok(s) => s,
    };
    let (dof, links) = (robot.dof(), robot.links().len());
    for g in &srdf.groups {
        let inside = g.joints.iter().all(|&j| j < dof) && g.links.iter().all(|&l| l < links);
        ensure!(inside; "{what}: group {} has {:?}, {:?}", g.name, g.joints, g.links);
    }
    for s in &srdf.group_states {
        ensure!(s.values.iter().all(|(j, _)| *j < dof); "{what}: state {:?}", s.values);
        ensure!(srdf.named_state(&s.name).is_some(); "{what}: state {} not found", s.name);
    }
    let passive = &srdf.passive_joints;
    ensure!(passive.iter().all(|&j| j < dof); "{what}: passive {passive:?}");
    for (a, b, _) in srdf.allowed_link_pairs(robot) {
        ensure!(a < links && b < links; "{what}: allowed pair ({a}, {b})");
    }
    Ok(())
}

/// Checks a URDF text: an error names its origin; an accepted robot has ordered limits,
/// positive velocity limits, forward kinematics that do not panic, and reads its SRDF.
fn check_urdf(text: &str, what: &str) -> Result<bool, TestCaseError> {
    let robot = match Robot::from_urdf_str(text, "fuzz.urdf") {
        Err(e) => {
            let m = e.to_string();
            ensure!(m.contains("fuzz.urdf"); "{what}: no file name: {m}");
            return Ok(false);
        }
        Ok(r) => r,
    };
    let (lo, hi) = (robot.lower_limits(), robot.upper_limits());
    let v = robot.velocity_limits();
    for j in 0..robot.dof() {
        ensure!(lo[j] < hi[j] && v[j] > 0.0; "{what}: joint {j}: [{}, {}], {}", lo[j], hi[j], v[j]);
    }
    let q: Vec<f64> = (0..lo.len()).map(|j| 0f64.clamp(lo[j], hi[j])).collect();
    let _ = robot.forward_kinematics(&q, &mut FkData::new(&robot));
    check_srdf(SRDF_TEXT, &robot, what)?;
    Ok(true)
}

proptest! {
    #![proptest_config(config(1000))]

    #[test]
    fn arbitrary_text_is_no_problem(text in prop_oneof![
        any::<String>(),
        "[\\[\\]a-z_=\"0-9., \n#{}+-]{0,160}",
    ]) {
        check_problem(&text, "fuzz.toml", "arbitrary text")?;
    }

    #[test]
    fn mutated_urdfs_load_or_say_why(edits in edits(Syntax::Xml)) {
        let (text, log) = mutate(URDF_TEXT, &edits, Syntax::Xml);
        check_urdf(&text, &log)?;
    }

    #[test]
    fn mutated_srdfs_load_or_say_why(edits in edits(Syntax::Xml)) {
        let (text, log) = mutate(SRDF_TEXT, &edits, Syntax::Xml);
        check_srdf(&text, clopema(), &log)?;
    }
}

proptest! {
    #![proptest_config(config(2000))]

    #[test]
    fn mutated_problems_parse_or_say_why(which in 0..2usize, edits in edits(Syntax::Toml)) {
        let (name, base) = PROBLEMS[which];
        let (text, log) = mutate(base, &edits, Syntax::Toml);
        check_problem(&text, name, &format!("{name}: {log}"))?;
    }
}

// ---------------------------------------------------------------------------------------
// Through the binary.

/// Longest a run may take (a good one takes under 0.1 s): past it the run is killed and
/// its case fails as a hang.
const RUN_LIMIT: Duration = Duration::from_secs(20);

/// A run's exit code (None: killed) and stderr.
type Outcome = (Option<i32>, String);

/// Runs fold-plan with `args` from the crate root, stdout discarded; kills it (by its id)
/// after [`RUN_LIMIT`].
fn run<S: AsRef<OsStr>>(args: &[S]) -> Outcome {
    use std::process::Stdio;
    let mut cmd = common::fold_plan();
    cmd.args(args).stdin(Stdio::null()).stdout(Stdio::null());
    let child = cmd.stderr(Stdio::piped()).spawn().expect("fold-plan runs");
    let (id, (tx, rx)) = (child.id().to_string(), std::sync::mpsc::channel());
    std::thread::spawn(move || tx.send(child.wait_with_output()));
    let Ok(out) = rx.recv_timeout(RUN_LIMIT) else {
        let _ = std::process::Command::new("kill")
            .args(["-KILL", &id])
            .status();
        return (None, String::new());
    };
    let out = out.expect("fold-plan ran");
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// No panic, no hang, exit 0, 1 or 2 (2 if `bad`), and a failure says why on stderr.
fn judge((code, err): &Outcome, bad: bool, what: &str) -> Check {
    let code = *code;
    ensure!(code.is_some(); "{what}: killed after {RUN_LIMIT:?} (or by a signal)");
    let panicked = err.contains("panicked") || err.contains("RUST_BACKTRACE");
    ensure!(!panicked; "{what}: panicked: {err}");
    ensure!(matches!(code, Some(0..=2)); "{what}: exit {code:?}: {err}");
    ensure!(!bad || code == Some(2); "{what}: exit {code:?} for bad input: {err}");
    let first = err.lines().find(|l| !l.trim().is_empty()).unwrap_or("");
    let said = first.starts_with("fold-plan: ") || first.starts_with("error: ");
    ensure!(code == Some(0) || said; "{what}: exit {code:?} and stderr {err:?}");
    Ok(())
}

type Ran = Result<Outcome, TestCaseError>;

/// Runs `cmd`, words in which FILE and OUT stand for paths in a fresh folder and SPEC for
/// `spec`, with `file` (name, bytes) written to FILE, and judges the run ([`judge`]);
/// after it the folder must hold that file alone: no output, no temporary file.
fn case(file: Option<(&str, &[u8])>, cmd: &str, spec: &str, bad: bool, what: &str) -> Ran {
    let dir = tempfile::tempdir().unwrap();
    let (name, bytes) = file.unwrap_or(("none", b""));
    let (path, out) = (dir.path().join(name), dir.path().join("out.json"));
    if file.is_some() {
        std::fs::write(&path, bytes).unwrap();
    }
    let args: Vec<std::ffi::OsString> = cmd
        .split_whitespace()
        .map(|w| match w {
            "FILE" => path.clone().into(),
            "OUT" => out.clone().into(),
            "SPEC" => spec.into(),
            w => w.into(),
        })
        .collect();
    let o = run(&args);
    judge(&o, bad, what)?;
    let found: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    let only = found.iter().eq(file.iter().map(|f| OsStr::new(f.0)));
    ensure!(only; "{what}: the folder holds {found:?}");
    Ok(o)
}

/// A plan of the default fold (towel, x_f = 0.4), made once per test run: its JSON, and
/// its text with the states (the value of "states") apart, a `STATES` marker in their
/// place: (the JSON, the rest, the states).
fn real_plan() -> &'static (serde_json::Value, String, String) {
    static PLAN: OnceLock<(serde_json::Value, String, String)> = OnceLock::new();
    PLAN.get_or_init(|| {
        let dir = tempfile::tempdir().unwrap();
        let out = dir.path().join("plan.json");
        let o = run(&[&argv(MAIN_JOB)[..], &["--out", out.to_str().unwrap()]].concat());
        assert_eq!(o.0, Some(0), "the default fold plans: {}", o.1);
        let text = std::fs::read_to_string(out).expect("the plan was written");
        let a = text.find("\n  \"states\": [").expect("the plan has states") + 13;
        let b = a + text[a..].find("\n  ]").expect("the states end") + 4;
        let rest = format!("{}STATES{}", &text[..a], &text[b..]);
        let json = serde_json::from_str(&text).expect("the plan is JSON");
        (json, rest, text[a..b].to_string())
    })
}

fn argv(line: &str) -> Vec<&str> {
    line.split_whitespace().collect()
}

/// The main job on CloPeMa, quiet (the towel problem's fold: x_f = 0.4).
const MAIN_JOB: &str = "--robot robots/clopema.urdf --quiet";

/// A mutated CloPeMa URDF as FILE, with CloPeMa's SRDF and joint limits.
const ROBOT_FILES: &str =
    "--robot FILE --srdf robots/clopema.srdf --joint-limits robots/clopema.joint_limits.yaml";

/// The task command on CloPeMa: reads the problem and the robot, plans nothing.
const TASK: &str = "task --robot robots/clopema.urdf --tries 1";

/// The shape of a plan file as `fold-plan verify` reads it.
#[derive(serde::Deserialize)]
#[allow(dead_code)]
struct PlanFile {
    schema: String,
    version: u32,
    problem: FoldSpec,
    coordinates: Vec<String>,
    robot_joints: Vec<String>,
    states: Vec<PlanState>,
}

/// The plan file `text` if `verify` must take it as good input (see the file's comment).
fn good_plan(text: &str) -> Option<PlanFile> {
    let f: PlanFile = serde_json::from_str(text).ok()?;
    let plan = &real_plan().0;
    let same = f.schema == plan["schema"] && Some(u64::from(f.version)) == plan["version"].as_u64();
    (same && f.problem.validate().is_ok()).then_some(f)
}

/// Largest joint value, rad, of a plan the CI property hands to `verify`: beyond it
/// verify's segment walk takes seconds to hours (see `verify_hangs_on_huge_joint_values`).
const VERIFY_SANE: f64 = 100.0;

/// Runs `verify` on the plan `text` and checks the outcome; with `sane`, a plan that is
/// good but has a joint value beyond [`VERIFY_SANE`] is skipped.
fn verify_text(text: &str, log: &str, sane: bool) -> Check {
    let good = good_plan(text);
    if let (true, Some(f)) = (sane, &good) {
        let over = |x: &f64| x.abs() > VERIFY_SANE;
        let huge = f.states.iter().any(|s| s.x.iter().any(over));
        prop_assume!(!huge, "a known bug: verify hangs on huge joint values");
    }
    let file = Some(("plan.json", text.as_bytes()));
    case(
        file,
        "verify FILE --robot robots/clopema.urdf",
        "",
        good.is_none(),
        log,
    )
    .map(drop)
}

/// The documented `--fold` syntax and ranges: comma-separated key=value items, keys x_f
/// and offset (m, within +-100 as fold.x_f and fold.offset) and yaw (degrees, +-180),
/// each at most once, with finite numbers.
fn fold_spec_valid(spec: &str) -> bool {
    let mut seen = Vec::new();
    !spec.trim().is_empty()
        && spec.split(',').all(|item| {
            let Some((k, v)) = item.split_once('=') else {
                return false;
            };
            let (k, x) = (k.trim(), v.trim().parse::<f64>());
            let bound = match k {
                "x_f" | "offset" => 100.0,
                "yaw" => 180.0,
                _ => return false,
            };
            let fresh = !seen.contains(&k);
            seen.push(k);
            fresh && x.is_ok_and(|x| x.is_finite() && x.abs() <= bound)
        })
}

/// A `--fold` spec: near-valid items (known, odd and repeated keys, odd numbers, no `=`,
/// empty items, spaces), or arbitrary printable text.
fn fold_spec() -> impl Strategy<Value = String> {
    let key = pool("x_f|offset|yaw| x_f |X_F||depth|x_f=1|yaw ");
    let value = prop_oneof![
        3 => (-1.0..1.0f64).prop_map(|v| format!("{v}")),
        2 => (-200.0..200.0f64).prop_map(|v| format!("{v}")),
        2 => number(),
        1 => pool("|abc|1,2|0.4.5| 0.4 |=|1e2"),
    ];
    let item = prop_oneof![
        6 => (key, value).prop_map(|(k, v)| format!("{k}={v}")),
        1 => Just(String::new()),
        1 => "[a-z_]{0,5}",
    ];
    prop_oneof![
        4 => prop::collection::vec(item, 1..3).prop_map(|v| v.join(",")),
        1 => "[ -~]{0,24}",
    ]
}

proptest! {
    #![proptest_config(config(300))]

    #[test]
    fn cli_refuses_mutated_problems(
        which in 0..2usize,
        edits in edits(Syntax::Toml),
        garble in proptest::option::weighted(0.1, any::<Index>()),
    ) {
        let (name, base) = PROBLEMS[which];
        let (text, mut what) = mutate(base, &edits, Syntax::Toml);
        let mut bytes = text.clone().into_bytes();
        if let Some(i) = &garble {
            bytes.insert(i.index(bytes.len() + 1), 0xff); // no longer UTF-8
            what += "; a 0xff byte inserted";
        }
        let what = format!("{name}: {what}");
        let bad = garble.is_some() || FoldSpec::from_toml_str(&text, name).is_err();
        let cmd = match bad {
            true => format!("{MAIN_JOB} --problem FILE --out OUT"),
            false => format!("{TASK} --problem FILE"),
        };
        case(Some(("problem.toml", &bytes)), &cmd, "", bad, &what)?;
    }

    #[test]
    fn cli_refuses_bad_fold_specs(spec in fold_spec()) {
        let what = format!("--fold {spec:?}");
        let bad = !fold_spec_valid(&spec);
        let cmd = match bad {
            true => format!("{MAIN_JOB} --out OUT --fold SPEC"),
            false => format!("{TASK} --fold SPEC"),
        };
        let o = case(None, &cmd, &spec, bad, &what)?;
        let named = o.1.contains("--fold") || o.1.contains("fold.");
        ensure!(!bad || named; "{what}: the fold is not named: {}", o.1);
    }

    #[test]
    fn cli_verify_refuses_mutated_plans(in_states in any::<bool>(), edits in edits(Syntax::Json)) {
        let (_, rest, states) = real_plan();
        let (text, log) = mutate(if in_states { states } else { rest }, &edits, Syntax::Json);
        let text = match in_states {
            true => rest.replacen("STATES", &text, 1),
            false => text.replacen("STATES", states, 1),
        };
        verify_text(&text, &format!("(states {in_states}) {log}"), true)?;
    }

    #[test]
    fn cli_refuses_mutated_urdfs(edits in edits(Syntax::Xml)) {
        let (text, what) = mutate(URDF_TEXT, &edits, Syntax::Xml);
        let bad = Robot::from_urdf_str(&text, "fuzz.urdf").is_err();
        let cmd = match bad {
            true => format!("--quiet --fold x_f=0.4 --out OUT {ROBOT_FILES}"),
            false => format!("task --tries 1 --fold x_f=0.4 {ROBOT_FILES}"),
        };
        case(Some(("robot.urdf", text.as_bytes())), &cmd, "", bad, &what)?;
    }
}

proptest! {
    // Each shrinking step of a hang takes RUN_LIMIT.
    #![proptest_config(Config { max_shrink_iters: 20, ..config(10) })]

    /// Found a bug on the code before verify skipped walking a segment over the joint step
    /// (372c263): verify walked a segment in steps of its resolution however long it was;
    /// an approach segment with the torso at 1e3 rad took 2 s, at 1e5 rad over a minute.
    /// Input: the real plan with states[k].x[0] (ext_axis) = 100000, or
    /// 18446744073709551616 as the fuzzer found it (`cli_verify_refuses_mutated_plans`,
    /// before [`VERIFY_SANE`]). Now refused or judged within the run limit.
    #[test]
    fn verify_judges_huge_joint_values_promptly(
        k in any::<Index>(),
        v in prop_oneof![Just(1e5), Just(1.8446744073709552e19), 1e4..1e300f64],
    ) {
        let mut doc = real_plan().0.clone();
        let k = k.index(doc["states"].as_array().unwrap().len());
        doc["states"][k]["x"][0] = serde_json::Value::from(v);
        let text = serde_json::to_string(&doc).unwrap();
        verify_text(&text, &format!("states[{k}].x[0] = {v}"), false)?;
    }

    /// Finds a bug: the URDF loader takes any range lower < upper, and the main job on a
    /// joint range of +-1e6 rad runs past its 2 s time limit for minutes (+-1e3: 5.5 s), in
    /// one projection RRT edge check of the approach (SegmentWalk::interior_along), which
    /// the time limit does not bound. Minimal input: robots/clopema.urdf with ext_axis
    /// lower="-1e6" upper="1e6", `--fold x_f=0.4 --time-limit 2` (found by hand: the CI
    /// properties plan nothing on a good URDF).
    #[test]
    fn huge_joint_ranges_are_refused_by_the_loader(
        k in any::<Index>(),
        v in prop_oneof![Just(1e6), 1e3..1e300f64],
    ) {
        // Accepted before: one RRT edge check of the approach walked the whole range, and
        // the main job overran --time-limit 2 for minutes at +-1e6.
        let limits: Vec<usize> = URDF_TEXT.match_indices("<limit lower=").map(|m| m.0).collect();
        let a = limits[k.index(limits.len())];
        let b = a + URDF_TEXT[a..].find("velocity").unwrap();
        let (head, tail) = (&URDF_TEXT[..a], &URDF_TEXT[b..]);
        let text = format!("{head}<limit lower=\"{}\" upper=\"{v}\" {tail}", -v);
        let e = Robot::from_urdf_str(&text, "fuzz.urdf").err();
        prop_assert!(e.is_some_and(|e| e.to_string().contains("within +-100")), "range +-{v} at byte {a}");
    }
}
