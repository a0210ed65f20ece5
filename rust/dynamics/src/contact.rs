//! Self-contact of the strip (paper Sect. 3.4: the analytical model lets the centreline
//! pass through itself; the dynamic strip does not when `self_contact` is named): node to
//! segment, a penalty `k/2 (t - dist)^2` for every node closer than the thickness `t` to a
//! segment that is not among its neighbours along the strip (`dist` the node-to-segment
//! distance; the segments never cross while the penalty holds). The force is exact; the
//! Newton matrix keeps only the parts of the contact stiffness inside the band (the node
//! and the segment are far apart along the strip), so Newton converges linearly while a
//! contact is active.

/// The contact parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Contact {
    /// strip thickness `t` (l)
    pub thickness: f64,
    /// penalty stiffness `k` (B/l^3 per pair)
    pub stiffness: f64,
}

/// The default penalty stiffness (B/l^3): a contact force of `|R| h ~ 1 B/l^2` per segment
/// pair presses in by `~1e-5 l`.
pub const CONTACT_STIFFNESS: f64 = 1e5;

/// One active pair: the point node `p` against the segment `(a, b)` at parameter `u`,
/// unit normal `n` from the segment to the point, gap `t - dist > 0`.
struct Touch {
    p: usize,
    a: usize,
    b: usize,
    u: f64,
    n: [f64; 2],
    pen: f64,
}

fn point_segment(q: &[f64], p: usize, a: usize, b: usize) -> (f64, f64, [f64; 2]) {
    let (px, py) = (q[3 * p], q[3 * p + 1]);
    let (ax, ay) = (q[3 * a], q[3 * a + 1]);
    let (bx, by) = (q[3 * b], q[3 * b + 1]);
    let (ex, ey) = (bx - ax, by - ay);
    let l2 = ex * ex + ey * ey;
    let u = if l2 > 0.0 {
        (((px - ax) * ex + (py - ay) * ey) / l2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    let (dx, dy) = (px - ax - u * ex, py - ay - u * ey);
    let d = dx.hypot(dy);
    let n = if d > 0.0 {
        [dx / d, dy / d]
    } else {
        [0.0, 0.0]
    };
    (d, u, n)
}

impl Contact {
    /// Segments within this many of each other along the strip are never in contact.
    fn skip(&self, elements: usize) -> usize {
        1 + (2.0 * self.thickness * elements as f64).ceil() as usize
    }

    fn touches(&self, q: &[f64], elements: usize) -> (Vec<Touch>, f64) {
        let skip = self.skip(elements);
        let t = self.thickness;
        let h = 1.0 / elements as f64;
        let mut out = Vec::new();
        let mut least = f64::INFINITY;
        let mid = |e: usize| {
            (
                0.5 * (q[3 * e] + q[3 * e + 3]),
                0.5 * (q[3 * e + 1] + q[3 * e + 4]),
            )
        };
        for e in 0..elements {
            let (mx, my) = mid(e);
            for p in 0..=elements {
                // the nodes of the segment and of its `skip` neighbours on either side
                if p + skip >= e && p <= e + 1 + skip {
                    continue;
                }
                // a segment of length ~h: no point is closer than its midpoint less h
                if (q[3 * p] - mx).hypot(q[3 * p + 1] - my) > h + t {
                    continue;
                }
                let (d, u, n) = point_segment(q, p, e, e + 1);
                least = least.min(d);
                if d < t {
                    out.push(Touch {
                        p,
                        a: e,
                        b: e + 1,
                        u,
                        n,
                        pen: t - d,
                    });
                }
            }
        }
        (out, least)
    }

    /// Adds the contact energy's gradient to `force` (all DOFs) and returns the energy and
    /// the least distance between non-neighbouring segments. With `matrix`, adds `ck`
    /// times the in-band part of the contact stiffness `k w_i w_j n n^T`.
    pub fn eval(
        &self,
        q: &[f64],
        elements: usize,
        force: &mut [f64],
        mut matrix: Option<(&crate::model::Pattern, &mut [f64], f64)>,
    ) -> (f64, f64) {
        let (touches, least) = self.touches(q, elements);
        let k = self.stiffness;
        let mut energy = 0.0;
        for c in &touches {
            energy += 0.5 * k * c.pen * c.pen;
            // d dist / d x_node = w n with w = 1 (point), -(1 - u), -u (segment ends)
            let nodes = [(c.p, 1.0), (c.a, -(1.0 - c.u)), (c.b, -c.u)];
            for &(node, w) in &nodes {
                for (j, nj) in c.n.iter().enumerate() {
                    // E = k/2 (t - dist)^2: dE/dx = -k (t - dist) d dist/dx
                    force[3 * node + j] -= k * c.pen * w * nj;
                }
            }
            if let Some((pat, vals, ck)) = matrix.as_mut() {
                for &(n1, w1) in &nodes {
                    for &(n2, w2) in &nodes {
                        if n1.abs_diff(n2) > 1 {
                            continue;
                        }
                        for i in 0..2 {
                            for j in 0..2 {
                                let (Some(r), Some(col)) =
                                    (pat.free_index(3 * n1 + i), pat.free_index(3 * n2 + j))
                                else {
                                    continue;
                                };
                                vals[pat.at(r, col)] += *ck * k * w1 * w2 * c.n[i] * c.n[j];
                            }
                        }
                    }
                }
            }
        }
        (energy, least)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The force is the gradient of the contact energy.
    #[test]
    fn force_is_the_energy_gradient() {
        // a strip of 8 elements folded so that segment 0 and segment 5 nearly touch
        let n = 8;
        let mut q = vec![0.0; 3 * (n + 1)];
        let pts = [
            (0.0, 0.0),
            (0.125, 0.0),
            (0.25, 0.0),
            (0.3, 0.1),
            (0.25, 0.2),
            (0.13, 0.03),
            (0.0, 0.2),
            (-0.1, 0.3),
            (-0.2, 0.4),
        ];
        for (i, (x, y)) in pts.iter().enumerate() {
            q[3 * i] = *x;
            q[3 * i + 1] = *y;
        }
        let c = Contact {
            thickness: 0.05,
            stiffness: 1e3,
        };
        let mut f = vec![0.0; q.len()];
        let (e0, least) = c.eval(&q, n, &mut f, None);
        assert!(e0 > 0.0 && least < 0.05);
        let h = 1e-7;
        for g in 0..q.len() {
            let (mut qp, mut qm) = (q.clone(), q.clone());
            qp[g] += h;
            qm[g] -= h;
            let mut dummy = vec![0.0; q.len()];
            let ep = c.eval(&qp, n, &mut dummy, None).0;
            let em = c.eval(&qm, n, &mut dummy, None).0;
            let fd = (ep - em) / (2.0 * h);
            assert!(
                (fd - f[g]).abs() < 1e-5 * (1.0 + f[g].abs()),
                "{g}: {fd} vs {}",
                f[g]
            );
        }
    }
}
