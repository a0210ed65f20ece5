//! Writes the reference verdicts of `tests/verdicts.rs`: the equilibria (`m <= 3`) of a
//! deterministic sample of random end conditions, each with its full verdict
//! ([`stability`]: verdict, unstable modes, the roots of `det A`) and the map's ([`judge`]).
//! Made once with the code the speed-ups of issue 15 started from, so that the test holds
//! every later version to the same verdicts:
//! `cargo run --release -p snaprs-stability --example verdict_reference > rust/stability/tests/data/verdicts.tsv`.
//!
//! One line an equilibrium, tab-separated: the family (`n` or `m.p`), `d`, `theta_0`,
//! `theta_l`, `beta`, `v` (the bits of each, hex: the shape is rebuilt by `Shape::at`), the
//! verdict (`S`, `U`, `C`), `n_unstable`, `ambiguous` (0/1), `critical_stable` (`-`, 0, 1),
//! the roots (`zeta` in shortest round-trip form, `d` after a double one; `-` for none), and
//! the judgement (`stable` 0/1, `critical` 0/1).
use snaprs_elastica::{equilibria, Ends, Family, Shape};
use snaprs_stability::{judge, stability, ScanOptions, Verdict};
use std::f64::consts::PI;

/// End conditions of the sample.
pub const POINTS: usize = 700;

fn main() {
    let mut state = 0x5eed_1515u64;
    let mut rnd = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let hex = |x: f64| format!("{:016x}", x.to_bits());
    for _ in 0..POINTS {
        let d = 0.02 + 0.96 * rnd();
        let ta = (2.0 * rnd() - 1.0) * PI;
        let ts = (2.0 * rnd() - 1.0) * PI;
        let Ok(ends) = Ends::from_as(d, ta, ts) else {
            continue;
        };
        for eq in equilibria(ends, 3) {
            let Ok(sh) = Shape::at(eq.family, eq.ends, eq.beta, eq.v) else {
                continue;
            };
            let (Ok(st), Ok(j)) = (
                stability(&sh, ScanOptions::default(), None),
                judge(&sh, ScanOptions::default()),
            ) else {
                continue;
            };
            let fam = match sh.family {
                Family::NonInflectional => "n".to_string(),
                Family::Inflectional { m, p } => format!("{m}.{p}"),
            };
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
            let roots = if st.zeta_roots.is_empty() {
                "-".to_string()
            } else {
                st.zeta_roots
                    .iter()
                    .zip(&st.double)
                    .map(|(z, &dbl)| format!("{z:e}{}", if dbl { "d" } else { "" }))
                    .collect::<Vec<_>>()
                    .join(",")
            };
            println!(
                "{fam}\t{}\t{}\t{}\t{}\t{}\t{verdict}\t{}\t{}\t{cs}\t{roots}\t{}\t{}",
                hex(sh.ends.d),
                hex(sh.ends.theta_0),
                hex(sh.ends.theta_l),
                hex(sh.beta),
                hex(sh.v),
                st.n_unstable,
                u8::from(st.ambiguous),
                u8::from(j.stable),
                u8::from(j.critical),
            );
        }
    }
}
