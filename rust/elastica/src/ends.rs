//! Kinematic end conditions (paper eqns `BCkinematics`, `thetasymeasym`, `shiftingrule`).

use std::f64::consts::PI;
use std::fmt;

/// Why end conditions were rejected.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EndsError {
    /// An argument is NaN or infinite.
    NotFinite { arg: &'static str, value: f64 },
    /// `d` must lie in `[0, 1]` (units of `l`; the strip is inextensible).
    Distance { value: f64 },
}

impl fmt::Display for EndsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            EndsError::NotFinite { arg, value } => write!(f, "{arg} must be finite, got {value}"),
            EndsError::Distance { value } => {
                write!(
                    f,
                    "d={value} is outside the allowed range [0, 1] (units of l)"
                )
            }
        }
    }
}

impl std::error::Error for EndsError {}

impl EndsError {
    /// Name of the offending argument.
    pub fn arg(&self) -> &'static str {
        match *self {
            EndsError::NotFinite { arg, .. } => arg,
            EndsError::Distance { .. } => "d",
        }
    }
}

/// End distance `d` (units of `l`) and end rotations `theta_0`, `theta_l` (radians,
/// unbounded: rotations, not inclinations).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ends {
    pub d: f64,
    pub theta_0: f64,
    pub theta_l: f64,
}

fn finite(arg: &'static str, value: f64) -> Result<f64, EndsError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(EndsError::NotFinite { arg, value })
    }
}

impl Ends {
    /// Checked end conditions: all finite, `0 <= d <= 1`.
    pub fn new(d: f64, theta_0: f64, theta_l: f64) -> Result<Ends, EndsError> {
        let d = finite("d", d)?;
        if !(0.0..=1.0).contains(&d) {
            return Err(EndsError::Distance { value: d });
        }
        Ok(Ends {
            d,
            theta_0: finite("theta_0", theta_0)?,
            theta_l: finite("theta_l", theta_l)?,
        })
    }

    /// From the antisymmetric and symmetric parts (eqn `thetasymeasym`):
    /// `theta_0 = theta_A - theta_S`, `theta_l = theta_A + theta_S`.
    pub fn from_as(d: f64, theta_a: f64, theta_s: f64) -> Result<Ends, EndsError> {
        let theta_a = finite("theta_A", theta_a)?;
        let theta_s = finite("theta_S", theta_s)?;
        Ends::new(d, theta_a - theta_s, theta_a + theta_s)
    }

    /// `theta_A = (theta_0 + theta_l) / 2`.
    pub fn theta_a(&self) -> f64 {
        0.5 * (self.theta_0 + self.theta_l)
    }

    /// `theta_S = (theta_l - theta_0) / 2`.
    pub fn theta_s(&self) -> f64 {
        0.5 * (self.theta_l - self.theta_0)
    }

    /// The `2 j pi` shift of eqn `shiftingrule` that brings `theta_A` into `[-pi, pi]`:
    /// returns `(shifted ends, 2 j pi)`; every equilibrium of `self` is one of the shifted
    /// ends with its rotation field plus `2 j pi` (eqn `transfperiod`).
    pub fn shifted(&self) -> (Ends, f64) {
        let shift = shift_of(self.theta_a());
        (
            Ends {
                d: self.d,
                theta_0: self.theta_0 - shift,
                theta_l: self.theta_l - shift,
            },
            shift,
        )
    }
}

/// The `2 j pi` of eqn `shiftingrule` for `theta_A`: `2 pi floor(1/2 + theta_A / (2 pi))`.
fn shift_of(theta_a: f64) -> f64 {
    2.0 * PI * (0.5 + theta_a / (2.0 * PI)).floor()
}

/// `theta_A` shifted into `[-pi, pi]` by eqn `shiftingrule`:
/// `theta_A - 2 pi floor(1/2 + theta_A / (2 pi))` (the `theta_A` of [`Ends::shifted`]).
pub fn shift_theta_a(theta_a: f64) -> f64 {
    theta_a - shift_of(theta_a)
}

/// `n` end conditions drawn uniformly from `d` in `[0, 1)`, `theta_A`, `theta_S` in
/// `[-pi, pi)` (eqn `thetasymeasym`) by a xorshift stream from `seed`: the fixed sample
/// the CPU-time harnesses (`examples/coldpoint`, the stability crate's `pointcost` and
/// `verdictcost`) share, so that their figures are of the same points.
pub fn uniform_sample(n: usize, seed: u64) -> Vec<Ends> {
    let mut state = seed.max(1);
    let mut rnd = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..n)
        .map(|_| {
            let d = rnd();
            let ta = (rnd() * 2.0 - 1.0) * std::f64::consts::PI;
            let ts = (rnd() * 2.0 - 1.0) * std::f64::consts::PI;
            Ends::new(d, ta - ts, ta + ts).expect("d in [0, 1), finite rotations")
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checks_and_conversions() {
        assert!(matches!(
            Ends::new(1.5, 0.0, 0.0),
            Err(EndsError::Distance { .. })
        ));
        assert!(matches!(
            Ends::new(-1e-300, 0.0, 0.0),
            Err(EndsError::Distance { .. })
        ));
        assert_eq!(Ends::new(0.5, f64::NAN, 0.0).unwrap_err().arg(), "theta_0");
        let e = Ends::from_as(0.6, 0.3, -0.5).unwrap();
        assert_eq!((e.theta_0, e.theta_l), (0.8, -0.2));
        assert!((e.theta_a() - 0.3).abs() < 1e-16 && (e.theta_s() + 0.5).abs() < 1e-16);
    }

    #[test]
    fn shift_rule_brings_theta_a_into_minus_pi_pi() {
        for ta in [-1000.0, -7.0, -3.0, 0.0, 3.2, 1000.0] {
            let e = Ends::from_as(0.4, ta, 0.7).unwrap();
            let (s, shift) = e.shifted();
            assert!(
                s.theta_a() >= -PI - 1e-9 && s.theta_a() <= PI + 1e-9,
                "{ta}"
            );
            assert!((s.theta_s() - 0.7).abs() < 1e-12);
            assert!(((shift / (2.0 * PI)).round() * 2.0 * PI - shift).abs() < 1e-9);
        }
    }

    #[test]
    fn shift_theta_a_is_the_shift_rule() {
        for ta in [-1000.0, -7.0, -PI, 0.0, PI, 3.2, 1000.0] {
            let a = shift_theta_a(ta);
            assert!((-PI..=PI).contains(&a), "{ta}");
            let e = Ends::new(0.4, ta, ta).unwrap();
            assert_eq!(a, ta - e.shifted().1);
        }
    }
}
