//! Marching squares: the zero contours of `f` (eqn `sistPOSnoflex` reduced to
//! `|(A, B)| = d`, `field`) on the `(v, omega)` grid, as paths of crossed grid edges.

/// An edge of the grid: along `v` (`omega = ws[j]` fixed) from row `i` to `i + 1`, or
/// along `omega` (`v = vs[i]` fixed) from column `j` to `j + 1`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(super) enum Edge {
    V { i: usize, j: usize },
    W { i: usize, j: usize },
}

/// Edge ids: `V` edges first.
pub(super) struct Edges {
    pub(super) nv: usize,
    pub(super) nw: usize,
}

impl Edges {
    pub(super) fn count(&self) -> usize {
        (self.nv - 1) * self.nw + self.nv * (self.nw - 1)
    }
    pub(super) fn id(&self, e: Edge) -> usize {
        match e {
            Edge::V { i, j } => i * self.nw + j,
            Edge::W { i, j } => (self.nv - 1) * self.nw + i * (self.nw - 1) + j,
        }
    }
    pub(super) fn edge(&self, id: usize) -> Edge {
        let nvv = (self.nv - 1) * self.nw;
        if id < nvv {
            Edge::V {
                i: id / self.nw,
                j: id % self.nw,
            }
        } else {
            let r = id - nvv;
            Edge::W {
                i: r / (self.nw - 1),
                j: r % (self.nw - 1),
            }
        }
    }
    pub(super) fn ends(&self, e: Edge) -> ((usize, usize), (usize, usize)) {
        match e {
            Edge::V { i, j } => ((i, j), (i + 1, j)),
            Edge::W { i, j } => ((i, j), (i, j + 1)),
        }
    }
}

/// A traced path of crossed edges, in order; `closed` if it returns to its start.
pub(super) struct Contour {
    pub(super) edges: Vec<usize>,
    pub(super) closed: bool,
}

pub(super) const NONE: usize = usize::MAX;

/// Marching squares on the signs of `f` (`f >= 0` counts as positive): the crossed
/// edges linked through the cells, walked into paths (open ones from their free ends
/// first, then the closed loops), in a fixed order.
pub(super) fn contours(vals: &[Option<f64>], nv: usize, nw: usize) -> Vec<Contour> {
    let ed = Edges { nv, nw };
    let at = |i: usize, j: usize| vals[i * nw + j];
    let crossed = |e: Edge| {
        let (a, b) = ed.ends(e);
        match (at(a.0, a.1), at(b.0, b.1)) {
            (Some(x), Some(y)) => (x >= 0.0) != (y >= 0.0),
            _ => false,
        }
    };
    let mut adj = vec![[NONE; 2]; ed.count()];
    let mut link = |a: usize, b: usize| {
        for (x, y) in [(a, b), (b, a)] {
            let slot = &mut adj[x];
            if slot[0] == NONE {
                slot[0] = y;
            } else if slot[1] == NONE {
                slot[1] = y;
            }
        }
    };
    for i in 0..nv - 1 {
        for j in 0..nw - 1 {
            let c = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
            let [Some(c00), Some(_), Some(_), Some(_)] = c else {
                continue;
            };
            // cyclic order: bottom (c00-c10), right (c10-c11), top (c11-c01), left (c01-c00)
            let sides = [
                Edge::V { i, j },
                Edge::W { i: i + 1, j },
                Edge::V { i, j: j + 1 },
                Edge::W { i, j },
            ];
            let hit: Vec<usize> = (0..4).filter(|&s| crossed(sides[s])).collect();
            let id = |s: usize| ed.id(sides[s]);
            match hit.len() {
                2 => link(id(hit[0]), id(hit[1])),
                4 => {
                    // a saddle: the cell's mean decides which diagonal pair is joined
                    let mean = c.iter().flatten().sum::<f64>() / 4.0;
                    if (mean >= 0.0) == (c00 >= 0.0) {
                        // c00 and c11 joined: cut off c10 (bottom, right) and c01 (top, left)
                        link(id(0), id(1));
                        link(id(2), id(3));
                    } else {
                        link(id(0), id(3));
                        link(id(1), id(2));
                    }
                }
                _ => {}
            }
        }
    }
    let degree = |e: usize| adj[e].iter().filter(|&&x| x != NONE).count();
    let mut seen = vec![false; ed.count()];
    let mut paths = Vec::new();
    let walk = |start: usize, seen: &mut Vec<bool>| -> Contour {
        let mut edges = vec![start];
        seen[start] = true;
        let mut cur = start;
        let mut closed = false;
        loop {
            let next = adj[cur].iter().copied().find(|&n| n != NONE && !seen[n]);
            match next {
                Some(n) => {
                    seen[n] = true;
                    edges.push(n);
                    cur = n;
                }
                None => {
                    if edges.len() > 2 && adj[cur].contains(&start) {
                        closed = true;
                    }
                    break;
                }
            }
        }
        Contour { edges, closed }
    };
    for pass in [1, 2] {
        for e in 0..ed.count() {
            if !seen[e] && degree(e) == pass && crossed(ed.edge(e)) {
                paths.push(walk(e, &mut seen));
            }
        }
    }
    paths
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Marching squares on synthetic fields: a circle is one closed path, a line across
    /// the grid an open one from edge to edge, two circles (a saddle between them) two
    /// paths; consecutive edges of a path always share a cell.
    #[test]
    fn contours_of_synthetic_fields() {
        let (nv, nw) = (41, 31);
        let field = |f: &dyn Fn(f64, f64) -> f64| -> Vec<Option<f64>> {
            (0..nv)
                .flat_map(|i| (0..nw).map(move |j| (i, j)))
                .map(|(i, j)| Some(f(i as f64 / 10.0 - 2.0, j as f64 / 10.0 - 1.5)))
                .collect()
        };
        let ed = Edges { nv, nw };
        // consecutive edges of a path share a cell
        let adjacent = |a: usize, b: usize| {
            let cells = |e: Edge| -> Vec<(usize, usize)> {
                match e {
                    Edge::V { i, j } => vec![(i, j), (i, j.wrapping_sub(1))],
                    Edge::W { i, j } => vec![(i, j), (i.wrapping_sub(1), j)],
                }
            };
            let (ca, cb) = (cells(ed.edge(a)), cells(ed.edge(b)));
            ca.iter().any(|c| cb.contains(c))
        };
        let circle = contours(&field(&|x, y| x * x + y * y - 1.0), nv, nw);
        assert_eq!(circle.len(), 1);
        assert!(circle[0].closed && circle[0].edges.len() > 40);
        let line = contours(&field(&|x, y| y - 0.3 * x - 0.05), nv, nw);
        assert_eq!(line.len(), 1);
        assert!(!line[0].closed);
        let two = contours(
            &field(&|x, y| ((x - 1.0).powi(2) + y * y - 0.9) * ((x + 1.0).powi(2) + y * y - 0.9)),
            nv,
            nw,
        );
        assert_eq!(two.len(), 2);
        for p in circle.iter().chain(&line).chain(&two) {
            for w in p.edges.windows(2) {
                assert!(
                    adjacent(w[0], w[1]),
                    "{:?} {:?}",
                    ed.edge(w[0]),
                    ed.edge(w[1])
                );
            }
        }
    }
}
