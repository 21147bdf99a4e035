//! The command line's text syntax, parsed into the library's typed values: `--fold
//! x_f=0.4,offset=..,yaw=..`, `--relax azimuth,elevation,torso|none`, `--eta`, ranges
//! `start:stop:step`, `--cases 0,1,2,3` and `--shard i/n`. Every error names the option and
//! the text at fault and says what was expected. Degrees appear only here (`yaw`).

use fold_plan::sweep::grid_values;
use fold_plan::task::validate::{within, ETA_RANGE};
use fold_plan::task::RelaxCase;

/// The values of `--fold`: each one given, or `None`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FoldLineArg {
    /// Folding-line position, m.
    pub x_f: Option<f64>,
    /// Shift along the folding line, m.
    pub offset: Option<f64>,
    /// Fold-line yaw, rad (given in degrees).
    pub yaw: Option<f64>,
    /// A point of a later fold's line, base y, m.
    pub y_f: Option<f64>,
}

const FOLD_SYNTAX: &str =
    "x_f=<metres>[,offset=<metres>][,yaw=<degrees>] (a later fold: x_f=..,y_f=..[,yaw=..])";

/// Parses `--fold x_f=0.4[,offset=..][,yaw=..][,y_f=..]`: x_f, offset and y_f in metres,
/// yaw in degrees (returned in radians). Unknown keys, non-numbers and non-finite values
/// are errors; which keys a fold may have is checked where the folds are put together.
pub fn parse_fold(arg: &str) -> Result<FoldLineArg, String> {
    let bad = |what: String| format!("--fold: {what}");
    if arg.trim().is_empty() {
        return Err(bad(format!("empty; expected {FOLD_SYNTAX}")));
    }
    let mut out = FoldLineArg::default();
    for item in arg.split(',') {
        let (key, value) = item
            .split_once('=')
            .ok_or_else(|| bad(format!("'{item}' is not key=value; expected {FOLD_SYNTAX}")))?;
        let (key, value) = (key.trim(), value.trim());
        let v: f64 = value
            .parse()
            .map_err(|_| bad(format!("{key}='{value}' is not a number")))?;
        if !v.is_finite() {
            return Err(bad(format!("{key}={value} is not finite")));
        }
        let slot = match key {
            "x_f" => &mut out.x_f,
            "y_f" => &mut out.y_f,
            "offset" => &mut out.offset,
            "yaw" => {
                if !(-180.0..=180.0).contains(&v) {
                    return Err(bad(format!("yaw={value}: expected degrees in [-180, 180]")));
                }
                &mut out.yaw
            }
            _ => {
                return Err(bad(format!(
                    "unknown key '{key}'; expected x_f (m), offset (m), yaw (degrees) or, for a later fold, y_f (m)"
                )))
            }
        };
        if slot.is_some() {
            return Err(bad(format!("{key} is given twice; give each key once")));
        }
        *slot = Some(if key == "yaw" { v.to_radians() } else { v });
    }
    Ok(out)
}

/// Which relaxations `--relax` turns on: (azimuth, elevation, torso).
pub fn parse_relax(arg: &str) -> Result<(bool, bool, bool), String> {
    let (mut a, mut e, mut t) = (false, false, false);
    if arg.trim() != "none" {
        for item in arg.split(',') {
            match item.trim() {
                "azimuth" => a = true,
                "elevation" => e = true,
                "torso" => t = true,
                other => {
                    return Err(format!(
                        "--relax: unknown relaxation '{other}'; expected a comma list of azimuth, elevation, torso, or none"
                    ))
                }
            }
        }
    }
    Ok((a, e, t))
}

/// Parses `--eta`: a positive finite weight-to-stiffness ratio, m^-3.
pub fn parse_eta(text: &str) -> Result<f64, String> {
    let v: f64 = text.trim().parse().map_err(|_| {
        format!(
            "--eta: '{text}' is not a number; expected a positive weight-to-stiffness ratio in m^-3"
        )
    })?;
    eta_in_range("--eta", v)
}

/// `v` as the value of the eta flag `flag`, if within [`ETA_RANGE`].
pub fn eta_in_range(flag: &str, v: f64) -> Result<f64, String> {
    within(flag, v, ETA_RANGE, "garment.eta (m^-3)")?;
    Ok(v)
}

/// Parses an inclusive range "start:stop:step" into its values ([`grid_values`]).
pub fn parse_range(text: &str) -> Result<Vec<f64>, String> {
    let parts: Vec<&str> = text.split(':').collect();
    let [a, b, s] = parts.as_slice() else {
        return Err(format!(
            "'{text}': expected start:stop:step, e.g. -1.0:1.0:0.02"
        ));
    };
    let num = |t: &str, what: &str| -> Result<f64, String> {
        t.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("'{text}': {what} '{t}' is not a finite number"))
    };
    let (a, b, s) = (num(a, "start")?, num(b, "stop")?, num(s, "step")?);
    let values = grid_values(a, b, s).map_err(|e| format!("'{text}': {e}"))?;
    // The grid rounds through v * 1e9, which overflows near 1.8e299 (found by fuzzing:
    // "2e299:4e299:2e299" gave [inf, inf]).
    if values.iter().any(|v| !v.is_finite()) {
        return Err(format!(
            "'{text}': values this large are not positions or angles (the grid overflows)"
        ));
    }
    Ok(values)
}

/// Parses `--cases`: a comma list of relaxation case numbers 0..=3, duplicates dropped.
pub fn parse_cases(text: &str) -> Result<Vec<RelaxCase>, String> {
    let mut out = Vec::new();
    for t in text.split(',') {
        let c = t
            .trim()
            .parse::<u8>()
            .ok()
            .and_then(RelaxCase::from_number)
            .ok_or_else(|| {
                format!("--cases '{text}': '{t}' is not a case; expected a list of 0, 1, 2, 3")
            })?;
        if !out.contains(&c) {
            out.push(c);
        }
    }
    Ok(out)
}

/// Parses `--shard i/n` (1-based, 1 <= i <= n).
pub fn parse_shard(text: &str) -> Result<(usize, usize), String> {
    let bad = || format!("--shard '{text}': expected i/n with 1 <= i <= n, e.g. 2/8");
    let (i, n) = text.split_once('/').ok_or_else(bad)?;
    let (i, n): (usize, usize) = (
        i.trim().parse().map_err(|_| bad())?,
        n.trim().parse().map_err(|_| bad())?,
    );
    if i == 0 || n == 0 || i > n {
        return Err(bad());
    }
    Ok((i, n))
}

/// `--shard auto`: the shard from a cluster scheduler's environment, read through `var`
/// (`std::env::var` in the binary). A Slurm job array gives `SLURM_ARRAY_TASK_ID`,
/// `SLURM_ARRAY_TASK_MIN`, `SLURM_ARRAY_TASK_COUNT` (and `SLURM_ARRAY_TASK_STEP` when the
/// array has a step): shard (id - min) / step + 1 of count. A Kubernetes Indexed Job gives
/// `JOB_COMPLETION_INDEX` (0-based); its count, which Kubernetes does not export, is
/// `FOLD_PLAN_SHARDS` (set it to the Job's `completions`). Every missing or bad value is
/// named.
pub fn shard_from_env(var: &dyn Fn(&str) -> Option<String>) -> Result<(usize, usize), String> {
    let int = |name: &str| -> Result<usize, String> {
        let v = var(name).ok_or_else(|| format!("--shard auto: {name} is not set"))?;
        v.trim()
            .parse()
            .map_err(|_| format!("--shard auto: {name} = '{v}': expected a whole number >= 0"))
    };
    let (i, n) = if var("SLURM_ARRAY_TASK_ID").is_some() {
        let (id, min, count) = (
            int("SLURM_ARRAY_TASK_ID")?,
            int("SLURM_ARRAY_TASK_MIN")?,
            int("SLURM_ARRAY_TASK_COUNT")?,
        );
        let step = match var("SLURM_ARRAY_TASK_STEP") {
            Some(_) => int("SLURM_ARRAY_TASK_STEP")?,
            None => 1,
        };
        if step == 0 || id < min || (id - min) % step != 0 {
            return Err(format!(
                "--shard auto: SLURM_ARRAY_TASK_ID = {id} is not on the array min {min} + k * step {step}"
            ));
        }
        ((id - min) / step + 1, count)
    } else if var("JOB_COMPLETION_INDEX").is_some() {
        let index = int("JOB_COMPLETION_INDEX")?;
        let count = int("FOLD_PLAN_SHARDS").map_err(|e| {
            format!("{e} (a Kubernetes Indexed Job: set it to the Job's completions)")
        })?;
        (index + 1, count)
    } else {
        return Err(
            "--shard auto: no shard in the environment: expected a Slurm job array \
            (SLURM_ARRAY_TASK_ID, SLURM_ARRAY_TASK_MIN, SLURM_ARRAY_TASK_COUNT) or a Kubernetes \
            Indexed Job (JOB_COMPLETION_INDEX with FOLD_PLAN_SHARDS)"
                .into(),
        );
    };
    if n == 0 || i > n {
        return Err(format!(
            "--shard auto: shard {i} of {n} from the environment: expected 1 <= i <= n"
        ));
    }
    Ok((i, n))
}

/// A `--seed` value: a whole number from 0 to 2^64 - 1 (clap would read "-1" as a flag).
pub fn parse_seed(text: &str) -> Result<u64, String> {
    text.trim()
        .parse()
        .map_err(|_| format!("'{text}': expected a whole number from 0 to {}", u64::MAX))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fold_lines_parse_in_metres_and_degrees_and_bad_ones_say_why() {
        let f = parse_fold("x_f=0.25,offset=-0.05,yaw=10").unwrap();
        assert_eq!(f.x_f, Some(0.25));
        assert_eq!(f.offset, Some(-0.05));
        let yaw = f.yaw.unwrap();
        assert!(
            (yaw - 10f64.to_radians()).abs() < 1e-15,
            "yaw given in degrees"
        );
        assert_eq!(parse_fold("yaw=0").unwrap().x_f, None);
        for (arg, needle) in [
            ("x_f=0.4,depth=3", "unknown key 'depth'"),
            ("x_f=abc", "'abc' is not a number"),
            ("x_f", "not key=value"),
            ("", "empty"),
            ("x_f=inf", "not finite"),
        ] {
            let e = parse_fold(arg).unwrap_err();
            assert!(e.contains("--fold") && e.contains(needle), "{arg}: {e}");
        }
    }

    #[test]
    fn shards_come_from_slurm_and_kubernetes_or_are_refused() {
        let env = |pairs: &'static [(&'static str, &'static str)]| {
            move |k: &str| {
                pairs
                    .iter()
                    .find(|(n, _)| *n == k)
                    .map(|(_, v)| v.to_string())
            }
        };
        let slurm = env(&[
            ("SLURM_ARRAY_TASK_ID", "7"),
            ("SLURM_ARRAY_TASK_MIN", "5"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
        ]);
        assert_eq!(shard_from_env(&slurm), Ok((3, 4)));
        let stepped = env(&[
            ("SLURM_ARRAY_TASK_ID", "8"),
            ("SLURM_ARRAY_TASK_MIN", "0"),
            ("SLURM_ARRAY_TASK_COUNT", "4"),
            ("SLURM_ARRAY_TASK_STEP", "4"),
        ]);
        assert_eq!(shard_from_env(&stepped), Ok((3, 4)));
        let k8s = env(&[("JOB_COMPLETION_INDEX", "0"), ("FOLD_PLAN_SHARDS", "2")]);
        assert_eq!(shard_from_env(&k8s), Ok((1, 2)));
        for (vars, needle) in [
            (env(&[]), "no shard in the environment"),
            (
                env(&[("SLURM_ARRAY_TASK_ID", "2")]),
                "SLURM_ARRAY_TASK_MIN is not set",
            ),
            (
                env(&[
                    ("SLURM_ARRAY_TASK_ID", "x"),
                    ("SLURM_ARRAY_TASK_MIN", "1"),
                    ("SLURM_ARRAY_TASK_COUNT", "2"),
                ]),
                "SLURM_ARRAY_TASK_ID = 'x'",
            ),
            (
                env(&[
                    ("SLURM_ARRAY_TASK_ID", "9"),
                    ("SLURM_ARRAY_TASK_MIN", "1"),
                    ("SLURM_ARRAY_TASK_COUNT", "4"),
                ]),
                "shard 9 of 4",
            ),
            (
                env(&[("JOB_COMPLETION_INDEX", "1")]),
                "FOLD_PLAN_SHARDS is not set",
            ),
            (
                env(&[("JOB_COMPLETION_INDEX", "2"), ("FOLD_PLAN_SHARDS", "2")]),
                "shard 3 of 2",
            ),
        ] {
            let e = shard_from_env(&vars).unwrap_err();
            assert!(e.contains(needle), "{e}");
        }
    }

    #[test]
    fn relaxations_eta_cases_and_shards_refuse_bad_text() {
        assert_eq!(parse_relax("azimuth,torso"), Ok((true, false, true)));
        assert_eq!(parse_relax("none"), Ok((false, false, false)));
        let e = parse_relax("azimuth,twist").unwrap_err();
        assert!(e.contains("'twist'") && e.contains("--relax"), "{e}");
        assert_eq!(parse_eta(" 3e4 "), Ok(3e4));
        for bad in ["-1", "0", "inf", "soft"] {
            let e = parse_eta(bad).unwrap_err();
            assert!(e.contains("--eta") && e.contains(bad), "{bad}: {e}");
        }
        assert_eq!(
            parse_cases("3,1,3").unwrap(),
            vec![RelaxCase::All, RelaxCase::ElevationAzimuth]
        );
        assert!(parse_cases("0,4").unwrap_err().contains("'4'"));
        assert_eq!(parse_shard("2/8"), Ok((2, 8)));
        for bad in ["0/8", "9/8", "2", "a/b"] {
            assert!(parse_shard(bad).unwrap_err().contains(bad), "{bad}");
        }
    }

    #[test]
    fn ranges_parse_without_drift_and_bad_ones_say_why() {
        let v = parse_range("-1.0:1.0:0.02").unwrap();
        assert_eq!(v.len(), 101);
        assert_eq!(v[0], -1.0);
        assert_eq!(v[50], 0.0);
        assert_eq!(v[65], 0.3);
        assert_eq!(v[100], 1.0);
        assert_eq!(parse_range("0.4:0.4:0.1").unwrap(), vec![0.4]);
        for (bad, needle) in [
            ("0:1:0.3", "does not divide"),
            ("0:1", "start:stop:step"),
            ("1:0:0.1", "start <= stop"),
            ("0:1:-0.1", "step of at least 1e-6"),
            ("0:0:-1", "step of at least 1e-6"),
            ("1e-10:1e-9:1e-10", "step of at least 1e-6"),
            ("0:10:1e-5", "at most 100001"),
            ("0:x:0.1", "stop 'x'"),
        ] {
            let e = parse_range(bad).unwrap_err();
            assert!(e.contains(needle) && e.contains(bad), "{bad}: {e}");
        }
    }

    /// Fuzzing of the command line's text syntax (issue 14; tests/fuzz_inputs.rs has the
    /// files and the binary): arbitrary and near-valid text, no panic, and what parses is
    /// finite and in range. CI runs the counts below with seed 14 and writes no
    /// regressions file; FOLD_PLAN_FUZZ_CASES=N multiplies the counts, PROPTEST_CASES sets
    /// them, PROPTEST_RNG_SEED the seed.
    mod fuzz {
        use super::*;
        use proptest::prelude::*;
        use proptest::test_runner::RngSeed;

        fn config(ci_cases: u32) -> ProptestConfig {
            let env = ProptestConfig::default();
            let times = std::env::var("FOLD_PLAN_FUZZ_CASES").ok();
            let times: u32 = times.map_or(1, |v| v.trim().parse().expect("a whole number"));
            let cases = std::env::var_os("PROPTEST_CASES").map_or(ci_cases * times, |_| env.cases);
            let fixed = Some(env.rng_seed).filter(|s| *s != RngSeed::Random);
            ProptestConfig {
                cases,
                failure_persistence: None,
                rng_seed: fixed.unwrap_or(RngSeed::Fixed(14)),
                ..env
            }
        }

        /// A number as text: odd forms, any f64 in three notations, small and huge ones.
        fn number() -> impl Strategy<Value = String> {
            let odd = "|nan|-nan|inf|-inf|infinity|NaN|1e309|-1e309|-0|+5|.5|5.|1_0|0x1| 1 |1e-320";
            prop_oneof![
                2 => proptest::sample::select(odd.split('|').collect::<Vec<_>>()).prop_map(String::from),
                1 => any::<f64>().prop_map(|v| format!("{v:?}")),
                1 => any::<f64>().prop_map(|v| format!("{v}")),
                1 => any::<f64>().prop_map(|v| format!("{v:e}")),
                3 => (-400.0..400.0f64).prop_map(|v| format!("{v}")),
                1 => (1e290..1e308f64).prop_map(|v| format!("{v:e}")),
            ]
        }

        /// A `--fold` spec: items of known, repeated, odd or no keys, or arbitrary text.
        fn fold_spec() -> impl Strategy<Value = String> {
            let key = proptest::sample::select(vec!["x_f", "offset", "yaw", " yaw ", "", "z"]);
            let item = prop_oneof![
                6 => (key, number()).prop_map(|(k, v)| format!("{k}={v}")),
                1 => "[ -~]{0,6}",
            ];
            prop_oneof![
                4 => prop::collection::vec(item, 0..4).prop_map(|v| v.join(",")),
                1 => any::<String>(),
            ]
        }

        /// A range: arbitrary text, three numbers, or start + k * step for a k that fits.
        fn range() -> impl Strategy<Value = String> {
            let start = prop_oneof![-1e3..1e3f64, 1e290..1e308f64, -1e308..-1e290f64];
            let stepped = (start, 1e-6..10.0f64, 0..1000u32)
                .prop_map(|(a, s, k)| format!("{a}:{}:{s}", a + f64::from(k) * s));
            // A step of the size of a huge start.
            let huge = (1e280..1e307f64, 1..100u32)
                .prop_map(|(a, k)| format!("{a:e}:{:e}:{a:e}", a * f64::from(k + 1)));
            prop_oneof![
                1 => any::<String>(),
                2 => (number(), number(), number()).prop_map(|(a, b, s)| format!("{a}:{b}:{s}")),
                3 => stepped,
                1 => huge,
            ]
        }

        proptest! {
            #![proptest_config(config(2000))]

            #[test]
            fn fold_specs_parse_to_finite_values_or_say_why(spec in fold_spec()) {
                match parse_fold(&spec) {
                    Ok(f) => {
                        for v in [f.x_f, f.offset, f.yaw].into_iter().flatten() {
                            prop_assert!(v.is_finite(), "{spec:?}: {f:?}");
                        }
                        let yaw = f.yaw.unwrap_or(0.0);
                        prop_assert!(yaw.abs() <= std::f64::consts::PI, "{spec:?}: yaw {yaw}");
                    }
                    Err(e) => prop_assert!(e.starts_with("--fold: "), "{spec:?}: {e}"),
                }
            }

            #[test]
            fn ranges_parse_to_ascending_grids_or_say_why(text in range()) {
                match parse_range(&text) {
                    Ok(v) => {
                        prop_assert!(!v.is_empty() && v.len() <= 100_001, "{text}: {}", v.len());
                        let up = v.windows(2).all(|w| w[0] <= w[1]);
                        prop_assert!(up, "{text}: not ascending");
                    }
                    Err(e) => prop_assert!(e.contains(&format!("'{text}'")), "{text}: {e}"),
                }
            }

            #[test]
            fn other_flags_never_panic(text in prop_oneof![any::<String>(), number()]) {
                let said = [
                    parse_relax(&text).err(),
                    parse_eta(&text).err(),
                    parse_cases(&text).err(),
                    parse_shard(&text).err(),
                    parse_seed(&text).err(),
                ];
                prop_assert!(said.iter().flatten().all(|e| !e.is_empty()), "{text:?}");
                if let Ok(eta) = parse_eta(&text) {
                    prop_assert!(eta.is_finite() && eta > 0.0, "{text:?}: {eta}");
                }
            }
        }

        proptest! {
            #![proptest_config(config(2000))]

            /// Finds a bug: grid_values rounds each value as (v * 1e9).round() / 1e9, which
            /// overflows to inf above 1.8e299. Minimal input: "2e299:4e299:2e299", parsed as
            /// [inf, inf]; `sweep --x-f 2e299:4e299:2e299` then plans two cells at x_f =
            /// inf (each "fold.x_f = inf" refused), exits 0 and writes its CSV.
            #[test]
            fn range_values_are_finite(text in range()) {
                if let Ok(v) = parse_range(&text) {
                    prop_assert!(v.iter().all(|x| x.is_finite()), "{text}: {:?}", &v[..v.len().min(3)]);
                }
            }
        }
    }
}
