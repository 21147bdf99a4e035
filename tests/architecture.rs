//! The layering of the crate, checked on its source: which top-level module may name
//! which (`crate::<module>` anywhere in a file, test modules excepted), and the size of
//! every source file. The rules are the ones the module docs state (DESIGN.md, "Modules").

use std::collections::BTreeMap;
use std::fs;
use std::path::{Path, PathBuf};

/// The library's top-level modules.
const MODULES: [&str; 10] = [
    "robot",
    "collision",
    "garment",
    "manifold",
    "planner",
    "task",
    "peer",
    "fold",
    "baseline",
    "sweep",
];

/// The layers under the application modules, bottom up, then the application modules.
const APPLICATION: [&str; 8] = [
    "robot",
    "collision",
    "garment",
    "manifold",
    "planner",
    "task",
    "fold",
    "baseline",
];

/// What each module may name besides itself. Everything else is refused.
fn allowed(module: &str) -> &'static [&'static str] {
    match module {
        "robot" => &[],
        // The one motion rule (planner::motion) is a leaf: see motion_rule_is_a_leaf.
        "collision" => &["robot", "planner::motion"],
        "garment" => &[],
        "manifold" => &[],
        // Generic: knows nothing of robots, garments or folds.
        "planner" => &["manifold"],
        "task" => &["robot", "collision", "garment", "manifold"],
        "peer" => &["manifold", "planner"],
        // The application layers: each may name every layer before it in APPLICATION.
        "fold" => &APPLICATION[..6],
        "baseline" => &APPLICATION[..7],
        "sweep" => &APPLICATION[..8],
        other => panic!("unknown module {other}"),
    }
}

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

/// Every `.rs` file under `dir`.
fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in fs::read_dir(dir).unwrap() {
        let p = entry.unwrap().path();
        if p.is_dir() {
            files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

/// The text of a file without its `#[cfg(test)]` modules (unit tests may use fixtures
/// from anywhere) and without comments.
fn code(text: &str) -> String {
    let mut out = String::new();
    let mut skipping = false;
    for line in text.lines() {
        let t = line.trim_start();
        if t.starts_with("#[cfg(test)]") {
            skipping = true;
        }
        if skipping {
            continue;
        }
        if t.starts_with("//") {
            continue;
        }
        out.push_str(line);
        out.push('\n');
    }
    out
}

/// The `crate::a::b` paths a file names, as "a" and "a::b".
fn named(text: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let mut rest = text;
    while let Some(i) = rest.find("crate::") {
        rest = &rest[i + "crate::".len()..];
        let path: String = rest
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':')
            .collect();
        let mut parts = path.split("::");
        let first = parts.next().unwrap_or("").to_string();
        let second = parts.next().unwrap_or("").to_string();
        out.push((first.clone(), format!("{first}::{second}")));
    }
    out
}

#[test]
fn every_module_names_only_the_layers_below_it() {
    let mut violations = Vec::new();
    let mut checked = 0;
    for module in MODULES {
        let mut list = Vec::new();
        let dir = src().join(module);
        if dir.is_dir() {
            files(&dir, &mut list);
        }
        let single = src().join(format!("{module}.rs"));
        if single.is_file() {
            list.push(single);
        }
        assert!(!list.is_empty(), "module {module} has no source");
        for f in list {
            checked += 1;
            let text = code(&fs::read_to_string(&f).unwrap());
            for (top, two) in named(&text) {
                let ok = top == module
                    || allowed(module).contains(&top.as_str())
                    || allowed(module).contains(&two.as_str());
                if !ok && MODULES.contains(&top.as_str()) {
                    violations.push(format!("{} names crate::{two}", f.display()));
                }
            }
        }
    }
    assert!(checked > 60, "only {checked} files checked");
    assert!(violations.is_empty(), "{violations:#?}");
}

/// The generic planner must not learn of folds, even through its names.
#[test]
fn the_planner_says_nothing_of_robots_garments_or_folds() {
    let mut list = Vec::new();
    files(&src().join("planner"), &mut list);
    for f in list {
        let text = code(&fs::read_to_string(&f).unwrap());
        for word in ["FoldTask", "Robot", "garment", "gripper", "StepKind"] {
            assert!(
                !text.contains(word),
                "{} mentions {word} outside its comments",
                f.display()
            );
        }
    }
}

/// The one motion rule names nothing of the crate, so that every layer may use it.
#[test]
fn motion_rule_is_a_leaf() {
    let text = code(&fs::read_to_string(src().join("planner/motion.rs")).unwrap());
    assert!(named(&text).is_empty(), "{:?}", named(&text));
    assert!(!text.contains("super::"));
}

/// The checker itself: it finds a forbidden name, and skips comments and test modules.
#[test]
fn the_layering_check_can_fail() {
    let bad = "use crate::task::FoldTask;\n// crate::fold in a comment\n#[cfg(test)]\nmod tests { use crate::sweep::grid; }\n";
    let found = named(&code(bad));
    assert_eq!(found, vec![("task".into(), "task::FoldTask".into())]);
}

/// Files small enough to read in one sitting (STYLE.md).
#[test]
fn no_source_file_is_over_800_lines() {
    let mut list = Vec::new();
    files(&src(), &mut list);
    let long: BTreeMap<String, usize> = list
        .iter()
        .map(|f| {
            (
                f.display().to_string(),
                fs::read_to_string(f).unwrap().lines().count(),
            )
        })
        .filter(|(_, n)| *n > 800)
        .collect();
    assert!(long.is_empty(), "{long:?}");
}
