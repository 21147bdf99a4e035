//! The depth-first search over arms: arm k's candidates are laddered against the paths of
//! the arms placed before it; once every arm has a path, the combination is checked.

use std::collections::hash_map::Entry;
use std::collections::{BTreeMap, HashMap, HashSet};
use std::rc::Rc;
use std::sync::Arc;

use super::candidates::{ArmCandidate, ArmVirtual};
use super::combine::{combine, CombineFailure};
use super::context::{Ctx, SearchStop};
use super::ladder::{arm_ladder, ArmFail, ArmPath, ArmStop};
use super::profile::{
    decode_state, profile, reach_map, reach_rows, Profile, ProfileGrids, ReachMap,
};
use crate::fold::{FoldPlanOptions, FoldPlanStats, Plan, VerifyReport};
use crate::robot::ik::IkScratch;
use crate::robot::FrameId;
use crate::task::FoldTask;

/// Mixing constant of the per-candidate seeds (2^64 / golden ratio, the usual Fibonacci
/// hashing multiplier): candidates with neighbouring indices get unrelated streams.
const SEED_MIX: u64 = 0x9E37_79B9_7F4A_7C15;

/// Profiles sought again per azimuth combination after a ladder failed along one.
pub const PROFILE_REPAIRS: usize = 8;

/// Rows checked with every arm placed together, over all the profiles of one azimuth
/// combination, before a profile is laddered without the check.
pub const LAZY_PAIR_CHECKS: usize = 5000;

/// Further paths of an arm (from other start branches) that the arms after it are
/// laddered against along a profile, when they fail against its cheapest path.
pub const LADDER_ALTERNATIVES: usize = 4;

/// How the ladders along one profile ended.
enum Along {
    /// A verified plan.
    Planned(Box<(Plan, VerifyReport)>),
    /// Some arm's ladder failed at this path point.
    Failed(usize),
    /// Every ladder passed; the combined path failed.
    Done,
}

/// Counts of dropped candidates by reason, with one example each.
#[derive(Default)]
pub(crate) struct Drops(BTreeMap<String, (usize, String)>);

impl Drops {
    fn add(&mut self, key: String, example: String) {
        let e = self.0.entry(key).or_insert((0, example));
        e.0 += 1;
    }

    /// The most frequent reason's line, if any (the first of equals).
    pub fn most_common(&self) -> Option<String> {
        let (k, (c, ex)) = self.0.iter().fold(
            None,
            |best: Option<(&String, &(usize, String))>, e| match best {
                Some(b) if b.1 .0 >= e.1 .0 => Some(b),
                _ => Some(e),
            },
        )?;
        Some(format!("{c} x {k} (e.g. {ex})"))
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
    /// Whether the torso and the elevations follow profiles (else constants per search).
    pub profiled: bool,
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
            let torso = vec![t; ctx.points.len()];
            return match combine(
                ctx,
                self.task,
                &torso,
                &paths,
                self.fopts,
                &mut self.scratch,
            ) {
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
            let torso = vec![t; ctx.points.len()];
            let virt = cand.along(&ctx.points, ctx.opts.elevation_ramp);
            match arm_ladder(
                ctx,
                k,
                &torso,
                &virt,
                placed,
                rng_seed,
                None,
                &mut self.scratch,
            ) {
                Ok(done) => {
                    let path = done.path;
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
                    let what = format!(
                        "torso {:.0} deg, azimuth {:.0} deg, elevation {:.0} deg",
                        t.to_degrees(),
                        cand.azimuth.to_degrees(),
                        cand.elevation.to_degrees()
                    );
                    self.arm_failed(k, what, f);
                }
            }
        }
        Ok(None)
    }

    /// Counts arm k's failure (`what` names the virtual joint values it had) and keeps
    /// the one that got farthest.
    fn arm_failed(&mut self, k: usize, what: String, f: ArmFail) {
        let pt = self.ctx.points[f.at];
        self.drops.add(
            format!(
                "{} in {}: {}",
                self.frames[k].0,
                pt.phase_name(),
                f.why.kind()
            ),
            format!("{what}: {} at {}", f.why, pt.describe()),
        );
        if self.farthest[k]
            .as_ref()
            .is_none_or(|b| f.reached > b.reached)
        {
            self.farthest[k] = Some(f);
        }
    }

    /// The search with profiles (`super::profile`): for every combination of the arms'
    /// azimuths, nominal first, the reach maps (computed once per arm and azimuth), the
    /// profile through their common cells, then each arm's ladder along it and the
    /// combined path. Ok(Some) a verified plan, Ok(None) no combination planned, Err a
    /// stop.
    pub fn profiled(
        &mut self,
        grids: &ProfileGrids,
        azimuths: &[f64],
        home_torso: f64,
    ) -> Result<Option<(Plan, VerifyReport)>, SearchStop> {
        let ctx = self.ctx;
        let ng = ctx.arms.len();
        let na = azimuths.len();
        // Every combination of azimuth indices (the grid is nominal first), by their sum.
        let mut combos: Vec<Vec<usize>> = vec![Vec::new()];
        for _ in 0..ng {
            combos = combos
                .into_iter()
                .flat_map(|c| {
                    (0..na).map(move |i| {
                        let mut c = c.clone();
                        c.push(i);
                        c
                    })
                })
                .collect();
        }
        combos.sort_by(|a, b| {
            let (sa, sb): (usize, usize) = (a.iter().sum(), b.iter().sum());
            sa.cmp(&sb).then_with(|| a.cmp(b))
        });
        let rows = reach_rows(&ctx.points);
        let deg = |v: f64| format!("{:.0} deg", v.to_degrees());
        let mut maps: HashMap<(usize, usize), Option<Rc<ReachMap>>> = HashMap::new();
        'combos: for combo in &combos {
            if let Some(why) = ctx.stop() {
                return Err(why);
            }
            self.stats.starts_tried += 1;
            let mut these = Vec::with_capacity(ng);
            for (k, &ai) in combo.iter().enumerate() {
                let m = match maps.entry((k, ai)) {
                    Entry::Occupied(o) => o.get().clone(),
                    Entry::Vacant(v) => v.insert(self.new_map(k, ai, azimuths, grids)?).clone(),
                };
                match m {
                    Some(m) => these.push(m),
                    None => continue 'combos,
                }
            }
            let refs: Vec<&ReachMap> = these.iter().map(|m| m.as_ref()).collect();
            // Lazy repair: the rows around where a ladder failed are blocked for the
            // profile's states there, and the profile sought again.
            let mut blocked = HashSet::new();
            let mut lazy_checks = 0;
            for _ in 0..=PROFILE_REPAIRS {
                let prof = loop {
                    let prof = match profile(&refs, grids, home_torso, &rows, &ctx.points, &blocked)
                    {
                        Ok(p) => p,
                        Err(at) => {
                            let az: Vec<String> = combo.iter().map(|&a| deg(azimuths[a])).collect();
                            self.drops.add(
                                "profile: no torso angle and elevations reach every arm".into(),
                                format!(
                                    "azimuths {} at {}",
                                    az.join(", "),
                                    ctx.points[at].describe()
                                ),
                            );
                            continue 'combos;
                        }
                    };
                    // Lazily, the arms together: each arm at its map's joint values on
                    // every row of the profile; the rows where they collide are blocked
                    // for their states and the profile sought again.
                    if ng < 2 || lazy_checks >= LAZY_PAIR_CHECKS {
                        break prof;
                    }
                    if let Some(why) = ctx.stop() {
                        return Err(why);
                    }
                    lazy_checks += rows.len();
                    let hits: Vec<usize> = (0..rows.len())
                        .filter(|&r| {
                            self.arms_collide(r, &refs, combo, azimuths, grids, &prof, &rows)
                        })
                        .collect();
                    if hits.is_empty() {
                        break prof;
                    }
                    blocked.extend(hits.into_iter().map(|r| (r, prof.states[r])));
                };
                match self.along_profile(combo, azimuths, &prof, &mut Vec::new())? {
                    Along::Planned(done) => return Ok(Some(*done)),
                    Along::Failed(at) => {
                        let r = rows.partition_point(|&i| i <= at).saturating_sub(1);
                        for rr in r..(r + 2).min(rows.len()) {
                            blocked.insert((rr, prof.states[rr]));
                        }
                    }
                    Along::Done => continue 'combos,
                }
            }
        }
        Ok(None)
    }

    /// Arm k's reach map for azimuth `ai`, counted; `None` (and the failure counted) if
    /// it dies on the way.
    fn new_map(
        &mut self,
        k: usize,
        ai: usize,
        azimuths: &[f64],
        grids: &ProfileGrids,
    ) -> Result<Option<Rc<ReachMap>>, SearchStop> {
        let ctx = self.ctx;
        let rng_seed = ctx
            .opts
            .seed
            .wrapping_mul(SEED_MIX)
            .wrapping_add((k * 64 + ai) as u64);
        let m = reach_map(ctx, k, azimuths[ai], grids, rng_seed, &mut self.scratch)?;
        self.tried[k] += 1;
        Ok(match m.dead_at {
            Some(at) => {
                let why = if m.dead_by_collision {
                    ArmStop::AllColliding
                } else {
                    ArmStop::NoIk
                };
                let f = ArmFail {
                    at,
                    reached: at,
                    why,
                };
                let what = format!(
                    "azimuth {:.0} deg, every torso angle and elevation",
                    azimuths[ai].to_degrees()
                );
                self.arm_failed(k, what, f);
                None
            }
            None => {
                self.survived[k] += 1;
                Some(Rc::new(m))
            }
        })
    }

    /// Whether the arms, each at its reach map's joint values for profile `prof`'s state
    /// on row r, collide.
    #[allow(clippy::too_many_arguments)]
    fn arms_collide(
        &self,
        r: usize,
        maps: &[&ReachMap],
        combo: &[usize],
        azimuths: &[f64],
        grids: &ProfileGrids,
        prof: &Profile,
        rows: &[usize],
    ) -> bool {
        let ctx = self.ctx;
        let (j, es) = decode_state(prof.states[r], maps.len(), grids);
        let pt = ctx.points[rows[r]];
        let mut x = ctx.home_state();
        if let Some(t) = ctx.torso {
            x[t] = grids.torso[j];
        }
        for (k, m) in maps.iter().enumerate() {
            let Some(q) = m.config(r, j, es[k]) else {
                return true;
            };
            ctx.arms[k].set(&mut x, q);
            ctx.set_virtual(&mut x, k, azimuths[combo[k]], grids.elevation[es[k]], pt);
        }
        ctx.any_collision(&x).is_some()
    }

    /// The arms' ladders along one profile, then the combined path: arm k's ladder against
    /// each of up to [`LADDER_ALTERNATIVES`] paths of the arms before it (their other
    /// branches), depth first.
    fn along_profile(
        &mut self,
        combo: &[usize],
        azimuths: &[f64],
        prof: &Profile,
        placed: &mut Vec<ArmPath>,
    ) -> Result<Along, SearchStop> {
        let ctx = self.ctx;
        let ng = ctx.arms.len();
        let k = placed.len();
        if k == ng {
            self.combos += 1;
            let paths: Vec<&ArmPath> = placed.iter().collect();
            return match combine(
                ctx,
                self.task,
                &prof.torso,
                &paths,
                self.fopts,
                &mut self.scratch,
            ) {
                Ok(done) => Ok(Along::Planned(Box::new(done))),
                Err(why) => {
                    self.drops.add(
                        format!("combined path: {}", why.kind()),
                        format!("profile: {why}"),
                    );
                    self.last_combined = Some(why);
                    Ok(Along::Done)
                }
            };
        }
        let ai = combo[k];
        let virt = ArmVirtual {
            azimuth: azimuths[ai],
            elevation: prof.elevation[k].clone(),
        };
        let rng_seed = ctx
            .opts
            .seed
            .wrapping_mul(SEED_MIX)
            .wrapping_add(((ng + k) * 64 + ai) as u64)
            .wrapping_add(1_000_003 * combo[..k].iter().sum::<usize>() as u64);
        // The cheapest path first; if the arms after it fail, the paths from its other
        // start branches.
        let ladder = |this: &mut Self, start: Option<usize>, placed: &[ArmPath]| {
            arm_ladder(
                ctx,
                k,
                &prof.torso,
                &virt,
                placed,
                rng_seed,
                start,
                &mut this.scratch,
            )
        };
        let first = match ladder(self, None, placed) {
            Ok(d) => d,
            Err(f) => {
                if f.why == ArmStop::Stopped {
                    if let Some(why) = ctx.stop() {
                        return Err(why);
                    }
                }
                let what = format!("azimuth {:.0} deg, profile", azimuths[ai].to_degrees());
                let at = f.at;
                self.arm_failed(k, what, f);
                return Ok(Along::Failed(at));
            }
        };
        let others: Vec<usize> = if k + 1 < ng {
            (0..first.starts)
                .filter(|&b| b != first.start)
                .take(LADDER_ALTERNATIVES)
                .collect()
        } else {
            Vec::new()
        };
        let mut next = Some(first.path);
        let mut others = others.into_iter();
        let mut outcome = Along::Done;
        loop {
            let path = match next.take() {
                Some(p) => p,
                None => {
                    let Some(b) = others.next() else { break };
                    match ladder(self, Some(b), placed) {
                        Ok(d) => d.path,
                        Err(f) => {
                            if f.why == ArmStop::Stopped {
                                if let Some(why) = ctx.stop() {
                                    return Err(why);
                                }
                            }
                            continue;
                        }
                    }
                }
            };
            placed.push(path);
            let r = self.along_profile(combo, azimuths, prof, placed)?;
            placed.pop();
            match r {
                Along::Planned(p) => return Ok(Along::Planned(p)),
                // The latest failure along the path is where the profile is repaired.
                Along::Failed(at) => {
                    outcome = match outcome {
                        Along::Failed(b) if b >= at => Along::Failed(b),
                        _ => Along::Failed(at),
                    }
                }
                Along::Done => {}
            }
        }
        Ok(outcome)
    }

    /// One line: which arm got how far.
    pub fn summary(&self, torsos: usize) -> String {
        let mut parts = Vec::new();
        for (k, f) in self.farthest.iter().enumerate() {
            let name = &self.frames[k].0;
            match (f, self.survived[k]) {
                (_, s) if s > 0 => parts.push(format!(
                    "{name}: {s} of {} {} survived",
                    self.tried[k],
                    if self.profiled {
                        "azimuths"
                    } else {
                        "candidates"
                    }
                )),
                (Some(f), _) => parts.push(format!(
                    "no IK branch for {name} survives {} ({}) for any of {} {}",
                    self.ctx.points[f.at].describe(),
                    f.why,
                    self.tried[k],
                    if self.profiled {
                        "azimuths with profiles".to_string()
                    } else {
                        format!("candidates over {torsos} torso angles")
                    }
                )),
                (None, _) => {}
            }
        }
        if self.profiled {
            if let Some(m) = self.drops.most_common() {
                parts.push(format!("most often: {m}"));
            }
        }
        if parts.is_empty() {
            "no candidate was tried".into()
        } else {
            parts.join("; ")
        }
    }
}
