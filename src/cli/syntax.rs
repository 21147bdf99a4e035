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
}

const FOLD_SYNTAX: &str = "x_f=<metres>[,offset=<metres>][,yaw=<degrees>]";

/// Parses `--fold x_f=0.4[,offset=..][,yaw=..]`: x_f and offset in metres, yaw in degrees
/// (returned in radians). Unknown keys, non-numbers and non-finite values are errors.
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
            "offset" => &mut out.offset,
            "yaw" => {
                if !(-180.0..=180.0).contains(&v) {
                    return Err(bad(format!("yaw={value}: expected degrees in [-180, 180]")));
                }
                &mut out.yaw
            }
            _ => {
                return Err(bad(format!(
                    "unknown key '{key}'; expected x_f (m), offset (m) or yaw (degrees)"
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
    grid_values(a, b, s).map_err(|e| format!("'{text}': {e}"))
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
}
