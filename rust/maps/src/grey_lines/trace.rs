//! The zero contours of `f` traced on the grid (paper Sect. 4, the grey lines of Fig.
//! `fig_map06abs`): each crossed edge refined by Brent's method ([`brent`]) to a zero of
//! `f`, a point of the grey line (an equilibrium of eqn `sistPOSnoflex` to rounding), in
//! runs along each contour.

use super::contour::{contours, Contour, Edge, Edges};
use super::field::{eval, sample, Branch, Param, SampleGrid};
use snaprs_elastica::roots::brent;
use snaprs_parallel::rayon_prelude::*;
use snaprs_parallel::with_pool;

/// The zero of `f` on a crossed edge.
pub(super) fn refine(br: Branch, d: f64, grid: &SampleGrid, e: Edge) -> Option<Param> {
    match e {
        Edge::V { i, j } => {
            let w = grid.ws[j];
            let (a, b) = (grid.at(i, j)?, grid.at(i + 1, j)?);
            let v = brent(
                |v| eval(br, d, Param { v, omega: w }).map_or(f64::NAN, |x| x.1),
                grid.vs[i],
                grid.vs[i + 1],
                br.f(a, d),
                br.f(b, d),
            );
            v.is_finite().then_some(Param { v, omega: w })
        }
        Edge::W { i, j } => {
            let r = grid.at(i, j)?.row;
            let (a, b) = (grid.at(i, j)?, grid.at(i, j + 1)?);
            let w = brent(
                |w| sample(&r, w).map_or(f64::NAN, |s| br.f(&s, d)),
                grid.ws[j],
                grid.ws[j + 1],
                br.f(a, d),
                br.f(b, d),
            );
            w.is_finite().then_some(Param {
                v: grid.vs[i],
                omega: w,
            })
        }
    }
}

/// The zero contours of `f` for each branch on the grid, as runs of refined points (one
/// per crossed grid edge, in order along the contour; a closed contour repeats its first
/// point at the end; a failed refinement splits a run).
pub(super) fn runs(
    d: f64,
    grid: &SampleGrid,
    branches: &[Branch],
    threads: usize,
) -> Vec<(Branch, Vec<Param>)> {
    let (nv, nw) = (grid.vs.len(), grid.nw());
    let ed = Edges { nv, nw };
    let mut paths: Vec<(Branch, Contour)> = Vec::new();
    for &br in branches {
        let vals: Vec<Option<f64>> = grid
            .samples
            .iter()
            .map(|s| s.as_ref().map(|s| br.f(s, d)))
            .collect();
        for p in contours(&vals, nv, nw) {
            paths.push((br, p));
        }
    }
    // every crossing refined at once
    let jobs: Vec<(Branch, usize)> = paths
        .iter()
        .flat_map(|(br, p)| p.edges.iter().map(move |&e| (*br, e)))
        .collect();
    let refined: Vec<Option<Param>> = with_pool(threads, || {
        jobs.par_iter()
            .map(|&(br, e)| refine(br, d, grid, ed.edge(e)))
            .collect()
    });
    let mut out = Vec::new();
    let mut next = refined.into_iter();
    for (br, path) in &paths {
        let mut pts: Vec<Option<Param>> = next.by_ref().take(path.edges.len()).collect();
        if path.closed {
            if let Some(first) = pts.first().copied() {
                pts.push(first);
            }
        }
        for run in pts.split(|p| p.is_none()) {
            let run: Vec<Param> = run.iter().flatten().copied().collect();
            if run.len() >= 2 {
                out.push((*br, run));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::super::field::grid_of;
    use super::*;

    /// The side `sigma = +1`, traced directly, is the image by Conf. c of `sigma = -1`
    /// (`omega -> -omega` at the same `v`): what `grey_lines::trace` relies on.
    #[test]
    fn sigma_plus_is_the_mirror_of_sigma_minus() {
        for d in [0.3, 0.6] {
            let g = grid_of(d);
            for m in 0..=2 {
                let minus: Vec<Param> = runs(d, &g, &[Branch::new(m, -1.0)], 1)
                    .into_iter()
                    .flat_map(|(_, r)| r)
                    .collect();
                let plus: Vec<Param> = runs(d, &g, &[Branch::new(m, 1.0)], 1)
                    .into_iter()
                    .flat_map(|(_, r)| r)
                    .collect();
                assert!(!minus.is_empty(), "d={d} m={m}: no line");
                let near = |p: &Param, set: &[Param]| {
                    set.iter()
                        .map(|q| (p.v - q.v).abs() / (1.0 + p.v) + (p.omega + q.omega).abs())
                        .fold(f64::INFINITY, f64::min)
                };
                for p in &plus {
                    assert!(near(p, &minus) < 1e-9, "d={d} m={m}: {p:?} has no mirror");
                }
                for p in &minus {
                    assert!(near(p, &plus) < 1e-9, "d={d} m={m}: {p:?} has no mirror");
                }
            }
        }
    }
}
