//! What the integration tests share (each test file compiles its own copy, and uses part of
//! it: hence the `allow(dead_code)`).

use snaprs_elastica::{equilibria, Ends, Family, Shape};
use snaprs_paths::{follow, FollowOptions, FollowedPath, LandingOptions, Path};
use snaprs_stability::{judge, ScanOptions};

/// The buckled strip (`m = 2`) with curvature sign `p` at `s = 0` that is stable at `ends`.
#[allow(dead_code)]
pub fn buckled(ends: Ends, p: u8) -> Option<Shape> {
    equilibria(ends, 2)
        .into_iter()
        .filter(|s| s.family == Family::Inflectional { m: 2, p })
        .find(|s| judge(s, ScanOptions::default()).is_ok_and(|j| j.stable))
}

/// `path` followed through its snaps with the default options, from the stable buckled
/// start with curvature sign `p` at its first end conditions (a test's setup: panics where
/// there is no such start or the path cannot be followed).
#[allow(dead_code)]
pub fn follow_buckled(path: &Path, p: u8) -> FollowedPath {
    let start = buckled(path.at(0.0), p).expect("a stable buckled start");
    follow(
        path,
        &start,
        FollowOptions::default(),
        LandingOptions::default(),
    )
    .expect("the path followed")
}

/// A small deterministic generator (xorshift), for random paths.
#[allow(dead_code)]
pub struct Rng(pub u64);

#[allow(dead_code)]
impl Rng {
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}
