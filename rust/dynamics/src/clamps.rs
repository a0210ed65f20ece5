//! The end kinematics: piecewise-linear keyframes of `d(t)`, `theta_0(t)`, `theta_l(t)`
//! (paper Sect. 5.2, Sim. I and II), in the frame of the analytical model (Fig. 1): the
//! end `s = 0` clamped at the origin with rotation `theta_0`, the end `s = l` at
//! `(d, 0)` with rotation `theta_l`. Time in `T = sqrt(rho l^4 / B)`.

use crate::DynamicsError;

/// Piecewise-linear end histories; `t` strictly increasing from 0.
#[derive(Debug, Clone, PartialEq)]
pub struct Keyframes {
    pub t: Vec<f64>,
    pub d: Vec<f64>,
    pub theta_0: Vec<f64>,
    pub theta_l: Vec<f64>,
}

/// The pose of both clamps: `(x, y, theta)` of the end `s = 0` and of the end `s = l`.
pub type Poses = [f64; 6];

impl Keyframes {
    /// Checked keyframes: equal lengths (at least 2), finite values, `t[0] = 0`, `t`
    /// strictly increasing, `0 <= d <= 1`.
    pub fn new(
        t: Vec<f64>,
        d: Vec<f64>,
        theta_0: Vec<f64>,
        theta_l: Vec<f64>,
    ) -> Result<Keyframes, DynamicsError> {
        let n = t.len();
        if n < 2 || d.len() != n || theta_0.len() != n || theta_l.len() != n {
            return Err(DynamicsError::Argument {
                arg: "t",
                msg: format!(
                    "t, d, theta_0, theta_l must have one equal length >= 2 (got {}, {}, {}, {})",
                    n,
                    d.len(),
                    theta_0.len(),
                    theta_l.len()
                ),
            });
        }
        for (name, v) in [
            ("t", &t),
            ("d", &d),
            ("theta_0", &theta_0),
            ("theta_l", &theta_l),
        ] {
            if let Some(i) = v.iter().position(|x| !x.is_finite()) {
                return Err(DynamicsError::Argument {
                    arg: name,
                    msg: format!("{} at index {i} is not finite", v[i]),
                });
            }
        }
        if t[0] != 0.0 {
            return Err(DynamicsError::Argument {
                arg: "t",
                msg: format!("t[0] = {} must be 0", t[0]),
            });
        }
        if let Some(i) = (1..n).find(|&i| t[i] <= t[i - 1]) {
            return Err(DynamicsError::Argument {
                arg: "t",
                msg: format!(
                    "t must increase strictly (t[{i}] = {} <= t[{}])",
                    t[i],
                    i - 1
                ),
            });
        }
        if let Some(i) = d.iter().position(|x| !(0.0..=1.0).contains(x)) {
            return Err(DynamicsError::Argument {
                arg: "d",
                msg: format!("d[{i}] = {} outside [0, 1] (units of l)", d[i]),
            });
        }
        Ok(Keyframes {
            t,
            d,
            theta_0,
            theta_l,
        })
    }

    /// Final time.
    pub fn end(&self) -> f64 {
        self.t[self.t.len() - 1]
    }

    /// The segment holding `t`, for a step that starts at `t` (the last segment at the end).
    pub fn segment(&self, t: f64) -> usize {
        let n = self.t.len();
        match self.t.iter().rposition(|&x| x <= t) {
            Some(i) => i.min(n - 2),
            None => 0,
        }
    }

    /// `(d, theta_0, theta_l)` at `t` on segment `i` (linear), and their rates.
    pub fn at(&self, i: usize, t: f64) -> ([f64; 3], [f64; 3]) {
        let dt = self.t[i + 1] - self.t[i];
        let w = (t - self.t[i]) / dt;
        let lin = |v: &[f64]| ((1.0 - w) * v[i] + w * v[i + 1], (v[i + 1] - v[i]) / dt);
        let (d, dd) = lin(&self.d);
        let (a, da) = lin(&self.theta_0);
        let (b, db) = lin(&self.theta_l);
        ([d, a, b], [dd, da, db])
    }

    /// `(d, theta_0, theta_l)` at any `t` in `[0, end]`.
    pub fn ends_at(&self, t: f64) -> [f64; 3] {
        self.at(self.segment(t), t).0
    }

    /// Clamp poses and their velocities at `t` on segment `i`.
    pub fn poses(&self, i: usize, t: f64) -> (Poses, Poses) {
        let ([d, a, b], [dd, da, db]) = self.at(i, t);
        ([0.0, 0.0, a, d, 0.0, b], [0.0, 0.0, da, dd, 0.0, db])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_between_keyframes_and_checked() {
        let k = Keyframes::new(
            vec![0.0, 1.0, 3.0],
            vec![0.4, 0.4, 0.6],
            vec![0.0, 1.0, 1.0],
            vec![0.0, -1.0, 0.0],
        )
        .unwrap();
        assert_eq!(k.segment(0.0), 0);
        assert_eq!(k.segment(1.0), 1);
        assert_eq!(k.segment(3.0), 1);
        let [d, a, b] = k.ends_at(2.0);
        assert!((d - 0.5).abs() < 1e-15 && (a - 1.0).abs() < 1e-15 && (b + 0.5).abs() < 1e-15);
        let bad = Keyframes::new(vec![0.0, 0.0], vec![0.4; 2], vec![0.0; 2], vec![0.0; 2]);
        assert!(matches!(bad, Err(DynamicsError::Argument { arg: "t", .. })));
        let bad = Keyframes::new(vec![0.0, 1.0], vec![0.4, 1.2], vec![0.0; 2], vec![0.0; 2]);
        assert!(matches!(bad, Err(DynamicsError::Argument { arg: "d", .. })));
    }
}
