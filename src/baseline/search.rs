//! The depth-first search over arms: arm k's candidates are laddered against the paths of
//! the arms placed before it; once every arm has a path, the combination is checked.

use std::collections::BTreeMap;
use std::sync::Arc;

use super::candidates::ArmCandidate;
use super::combine::{combine, CombineFailure};
use super::context::{Ctx, SearchStop};
use super::ladder::{arm_ladder, ArmFail, ArmPath, ArmStop};
use crate::fold::{FoldPlanOptions, FoldPlanStats, Plan, VerifyReport};
use crate::robot::ik::IkScratch;
use crate::robot::FrameId;
use crate::task::FoldTask;

/// Mixing constant of the per-candidate seeds (2^64 / golden ratio, the usual Fibonacci
/// hashing multiplier): candidates with neighbouring indices get unrelated streams.
const SEED_MIX: u64 = 0x9E37_79B9_7F4A_7C15;

/// Counts of dropped candidates by reason, with one example each.
#[derive(Default)]
pub(crate) struct Drops(BTreeMap<String, (usize, String)>);

impl Drops {
    fn add(&mut self, key: String, example: String) {
        let e = self.0.entry(key).or_insert((0, example));
        e.0 += 1;
    }

    /// One line per reason: "3 x r1 in the fold: no IK solution (e.g. ...)".
    pub fn lines(&self) -> Vec<String> {
        self.0
            .iter()
            .map(|(k, (c, ex))| format!("{c} x {k} (e.g. {ex})"))
            .collect()
    }
}

pub(crate) struct Search<'a> {
    pub ctx: &'a Ctx<'a>,
    pub task: &'a Arc<FoldTask>,
    pub cands: &'a [(usize, usize, ArmCandidate)],
    pub fopts: &'a FoldPlanOptions,
    pub frames: &'a [(String, FrameId)],
    pub stats: FoldPlanStats,
    pub drops: Drops,
    pub farthest: Vec<Option<ArmFail>>,
    /// Per arm: candidates whose ladder survived, and candidates tried.
    pub survived: Vec<usize>,
    pub tried: Vec<usize>,
    pub combos: usize,
    /// The last combination's failure.
    pub last_combined: Option<CombineFailure>,
    pub scratch: IkScratch,
}

impl Search<'_> {
    /// Ok(Some) a verified plan, Ok(None) nothing with these placed arms, Err a stop.
    pub fn arm(
        &mut self,
        k: usize,
        ti: usize,
        t: f64,
        placed: &mut Vec<ArmPath>,
    ) -> Result<Option<(Plan, VerifyReport)>, SearchStop> {
        let ctx = self.ctx;
        let ng = ctx.arms.len();
        if k == ng {
            if let Some(why) = ctx.stop() {
                return Err(why);
            }
            self.combos += 1;
            let paths: Vec<&ArmPath> = placed.iter().collect();
            return match combine(ctx, self.task, t, &paths, self.fopts, &mut self.scratch) {
                Ok(done) => Ok(Some(done)),
                Err(why) => {
                    self.drops.add(
                        format!("combined path: {}", why.kind()),
                        format!("torso {:.0} deg: {why}", t.to_degrees()),
                    );
                    self.last_combined = Some(why);
                    Ok(None)
                }
            };
        }
        let mut survivors = 0;
        for (ai, ei, cand) in self.cands {
            if let Some(why) = ctx.stop() {
                return Err(why);
            }
            self.stats.starts_tried += 1;
            self.tried[k] += 1;
            let rng_seed = ctx
                .opts
                .seed
                .wrapping_mul(SEED_MIX)
                .wrapping_add((((ti * 4 + k) * 64 + ai) * 64 + ei) as u64)
                .wrapping_add(1_000_003 * placed.len() as u64);
            match arm_ladder(ctx, k, t, cand, placed, rng_seed, &mut self.scratch) {
                Ok(path) => {
                    self.survived[k] += 1;
                    placed.push(path);
                    let r = self.arm(k + 1, ti, t, placed)?;
                    placed.pop();
                    if r.is_some() {
                        return Ok(r);
                    }
                    survivors += 1;
                    if survivors >= ctx.opts.survivors_per_arm {
                        return Ok(None);
                    }
                }
                Err(f) => {
                    if f.why == ArmStop::Stopped {
                        if let Some(why) = ctx.stop() {
                            return Err(why);
                        }
                    }
                    let pt = ctx.points[f.at];
                    self.drops.add(
                        format!(
                            "{} in {}: {}",
                            self.frames[k].0,
                            pt.phase_name(),
                            f.why.kind()
                        ),
                        format!(
                            "torso {:.0} deg, azimuth {:.0} deg, elevation {:.0} deg: {} at {}",
                            t.to_degrees(),
                            cand.azimuth.to_degrees(),
                            cand.elevation.to_degrees(),
                            f.why,
                            pt.describe()
                        ),
                    );
                    if self.farthest[k]
                        .as_ref()
                        .is_none_or(|b| f.reached > b.reached)
                    {
                        self.farthest[k] = Some(f);
                    }
                }
            }
        }
        Ok(None)
    }

    /// One line: which arm got how far.
    pub fn summary(&self, torsos: usize) -> String {
        let mut parts = Vec::new();
        for (k, f) in self.farthest.iter().enumerate() {
            let name = &self.frames[k].0;
            match (f, self.survived[k]) {
                (_, s) if s > 0 => parts.push(format!(
                    "{name}: {s} of {} candidates survived",
                    self.tried[k]
                )),
                (Some(f), _) => parts.push(format!(
                    "no IK branch for {name} survives {} ({}) for any of {} candidates over {torsos} torso angles",
                    self.ctx.points[f.at].describe(),
                    f.why,
                    self.tried[k]
                )),
                (None, _) => {}
            }
        }
        if parts.is_empty() {
            "no candidate was tried".into()
        } else {
            parts.join("; ")
        }
    }
}
