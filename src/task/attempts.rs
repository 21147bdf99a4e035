//! What the search learns of a task across its plans (how fast a plan is found, never
//! which).

use std::sync::atomic::{AtomicU32, Ordering};

/// How the first backward attempts of a task's plans went: those whose release succeeded,
/// and of them those that failed later (in the fold, mostly, after following most of it).
/// The search reads it to choose what the other thread does during a plan's first
/// attempt ([`crate::fold::plan_fold`]); it changes how fast a plan is found, never which.
#[derive(Debug, Default)]
pub struct FirstAttempts {
    tried: AtomicU32,
    failed: AtomicU32,
}

impl FirstAttempts {
    /// Adds a first attempt whose release succeeded, and whether it failed after that.
    pub fn record(&self, failed: bool) {
        self.tried.fetch_add(1, Ordering::Relaxed);
        if failed {
            self.failed.fetch_add(1, Ordering::Relaxed);
        }
    }

    /// Whether more than a third of those recorded failed (false before any).
    pub fn often_fail(&self) -> bool {
        let (tried, failed) = (
            self.tried.load(Ordering::Relaxed),
            self.failed.load(Ordering::Relaxed),
        );
        3 * failed > tried
    }
}

#[cfg(test)]
mod tests {
    use super::FirstAttempts;

    /// Follows the next end's fold ahead only where more than a third of the first
    /// attempts recorded failed.
    #[test]
    fn first_attempts_fail_often_above_a_third() {
        let a = FirstAttempts::default();
        assert!(!a.often_fail(), "nothing recorded");
        a.record(true);
        assert!(a.often_fail(), "1 of 1 failed");
        a.record(false);
        a.record(false);
        assert!(!a.often_fail(), "1 of 3 failed");
        a.record(true);
        assert!(a.often_fail(), "2 of 4 failed");
    }
}
