//! The verdicts on a deterministic sample of 2276 equilibria (`m <= 3` at 700 random end
//! conditions, `examples/verdict_reference.rs`) against those the code gave before the
//! speed-ups of issue 15 (`tests/data/verdicts.tsv`): the same verdict, unstable modes,
//! `ambiguous` and `critical_stable` of [`stability`] (this one except where rounding noise
//! decides it, [`noise_decided`]), the same judgement of [`judge`], and the same roots of
//! `det A` within [`ROOT_TOL`] ([`AT_ONE_TOL`] at 1). Debug builds check every
//! [`DEBUG_STRIDE`]-th equilibrium (`cargo test --release` all of them).

use snaprs_elastica::{Ends, Family, Shape};
use snaprs_stability::profile::GAMMA_L_MAX;
use snaprs_stability::verdict::{VARIATION_TOL, ZETA_ONE_TOL};
use snaprs_stability::{judge, stability, ScanOptions, Stability, Verdict};

/// How far a root of `det A` may move: the roots are refined to `1e-13` (the width of the
/// last bracket) on the same discrete problem, whose rounding (the orthonormalisation, the
/// order of the sums) moves a simple root by far less; the roots next to 1 of a loop
/// sliding between straight parts, where `det A` jumps between two values across a width
/// of ~`1e-13`, by up to a bisection step.
const ROOT_TOL: f64 = 1e-12;

/// How far a root within [`ZETA_ONE_TOL`] of 1 may move (a root "at 1": the verdict is the
/// critical case, its value matters against `ZETA_ONE_TOL` only; the sliding mode's `det A`
/// is conditioned like `exp(gamma dist)` there): a tenth of it.
const AT_ONE_TOL: f64 = 1e-10;

/// Debug builds (`cargo test`) judge every this-th equilibrium of the sample.
const DEBUG_STRIDE: usize = 10;

/// A critical state on the uniform grid (`gamma l <= GAMMA_L_MAX`) that is not a full
/// period, decided by its higher variations, with `delta^3 V` below `NOISE` times the
/// threshold of a null one: in the sample these are all loops sliding between straight
/// parts (`gamma l` 40-60, the root within `1e-8` of 1), whose `delta^3 V` is rounding
/// noise of the eigenfunction (it moves by factors 1.1-10 between two roundings of the same
/// equilibrium, across the threshold for one of the 30; the graded grid reports these
/// undecided, `crate::graded`). Their `critical_stable` is not held to the reference.
fn noise_decided(st: &Stability, gamma_l: f64) -> bool {
    const NOISE: f64 = 1e6;
    st.verdict == Verdict::Critical
        && gamma_l <= GAMMA_L_MAX
        && st.reduced_quartic.is_none()
        && st
            .variations
            .is_some_and(|v| v[0].abs() <= NOISE * VARIATION_TOL * (gamma_l * gamma_l).max(1.0))
}

fn bits(s: &str) -> f64 {
    f64::from_bits(u64::from_str_radix(s, 16).expect("hex bits"))
}

#[test]
fn verdicts_are_those_of_the_reference() {
    let data = include_str!("data/verdicts.tsv");
    let stride = if cfg!(debug_assertions) {
        DEBUG_STRIDE
    } else {
        1
    };
    let (mut checked, mut worst, mut worst_at_one) = (0, 0.0f64, 0.0f64);
    let mut noise_flips = 0;
    for (line_no, line) in data.lines().enumerate().step_by(stride) {
        let f: Vec<&str> = line.split('\t').collect();
        assert_eq!(f.len(), 13, "line {line_no}: {line}");
        let family = match f[0] {
            "n" => Family::NonInflectional,
            mp => {
                let (m, p) = mp.split_once('.').expect("m.p");
                Family::Inflectional {
                    m: m.parse().unwrap(),
                    p: p.parse().unwrap(),
                }
            }
        };
        let ends = Ends::new(bits(f[1]), bits(f[2]), bits(f[3])).unwrap();
        let sh = Shape::at(family, ends, bits(f[4]), bits(f[5])).unwrap();
        let st = stability(&sh, ScanOptions::default(), None).unwrap();
        let j = judge(&sh, ScanOptions::default()).unwrap();
        let verdict = match st.verdict {
            Verdict::Stable => "S",
            Verdict::Unstable => "U",
            Verdict::Critical => "C",
        };
        let cs = match st.critical_stable {
            None => "-",
            Some(false) => "0",
            Some(true) => "1",
        };
        let got = (
            verdict,
            st.n_unstable.to_string(),
            u8::from(st.ambiguous).to_string(),
            u8::from(j.critical).to_string(),
        );
        let want = (f[6], f[7].to_string(), f[8].to_string(), f[12].to_string());
        assert_eq!(
            got, want,
            "line {line_no}: {line}: roots {:?}",
            st.zeta_roots
        );
        // whether a critical state is stable: the same, except where the uniform grid's
        // higher variations decide it by a delta^3 V that is rounding noise
        let noisy = noise_decided(&st, sh.gamma_l());
        if (cs, u8::from(j.stable).to_string()) != (f[9], f[11].to_string()) {
            assert!(
                noisy,
                "line {line_no}: {line}: critical_stable {cs}, judged stable {}",
                j.stable
            );
            noise_flips += 1;
        }
        let roots: Vec<(f64, bool)> = if f[10] == "-" {
            Vec::new()
        } else {
            f[10]
                .split(',')
                .map(|r| match r.strip_suffix('d') {
                    Some(z) => (z.parse().unwrap(), true),
                    None => (r.parse().unwrap(), false),
                })
                .collect()
        };
        assert_eq!(
            roots.len(),
            st.zeta_roots.len(),
            "line {line_no}: {line}: {:?}",
            st.zeta_roots
        );
        for ((z, dbl), (got_z, got_d)) in roots.iter().zip(st.zeta_roots.iter().zip(&st.double)) {
            assert_eq!(dbl, got_d, "line {line_no}: {line}");
            let dz = (z - got_z).abs();
            let tol = if 1.0 - z > ZETA_ONE_TOL {
                worst = worst.max(dz);
                ROOT_TOL
            } else {
                worst_at_one = worst_at_one.max(dz);
                AT_ONE_TOL
            };
            assert!(
                dz <= tol,
                "line {line_no}: {line}: root {got_z} against {z}"
            );
        }
        checked += 1;
    }
    println!(
        "{checked} equilibria checked, largest root change {worst:e} ({worst_at_one:e} at 1), \
         {noise_flips} critical ones decided otherwise by a noisy delta^3 V"
    );
    assert!(noise_flips * 100 <= checked, "{noise_flips} of {checked}");
    assert!(checked * stride >= 2200, "{checked}");
}
