//! The verdicts on a deterministic sample of 2276 equilibria (`m <= 3` at 700 random end
//! conditions, `examples/verdict_reference.rs`) against those the code gave before the
//! speed-ups of issue 15 (`tests/data/verdicts.tsv`): the same verdict, unstable modes,
//! `ambiguous` and `critical_stable` of [`stability`], the same judgement of [`judge`],
//! and the same roots of `det A` within [`ROOT_TOL`] ([`AT_ONE_TOL`] at 1). Debug builds check every
//! [`DEBUG_STRIDE`]-th equilibrium (`cargo test --release` all of them).

use snaprs_elastica::{Ends, Family, Shape};
use snaprs_stability::verdict::ZETA_ONE_TOL;
use snaprs_stability::{judge, stability, ScanOptions, Verdict};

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
            cs,
            u8::from(j.stable).to_string(),
            u8::from(j.critical).to_string(),
        );
        let want = (
            f[6],
            f[7].to_string(),
            f[8].to_string(),
            f[9],
            f[11].to_string(),
            f[12].to_string(),
        );
        assert_eq!(
            got, want,
            "line {line_no}: {line}: roots {:?}",
            st.zeta_roots
        );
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
    println!("{checked} equilibria checked, largest root change {worst:e} ({worst_at_one:e} at 1)");
    assert!(checked * stride >= 2200, "{checked}");
}
