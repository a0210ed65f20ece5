//! The map over a grid: independent of tiling and threads (bitwise), the same as
//! enumerating every point, and counts of stable states as in the paper (1 to 3).

use snaprs_maps::{grid, point, MapGrid, MapSpec, Plane, Point, PointOptions};
use std::f64::consts::PI;

fn spec(d: f64, n: usize, coarse: usize) -> MapSpec {
    let axis: Vec<f64> = (0..n).map(|i| PI * i as f64 / (n - 1) as f64).collect();
    MapSpec {
        grid: MapGrid {
            d,
            plane: Plane::ThetaAThetaS,
            a: axis.clone(),
            b: axis,
        },
        opts: PointOptions::default(),
        coarse,
    }
}

/// Debug builds (the CI's `cargo test`) run small maps; release ones the sizes given.
fn size(release: usize, debug: usize) -> usize {
    if cfg!(debug_assertions) {
        debug
    } else {
        release
    }
}

#[test]
fn tiles_and_threads_do_not_change_the_map() {
    let s = spec(0.6, size(33, 11), 4);
    let reference = grid::run_map(&s, 1, 1);
    for (tile, threads) in [(2, 2), (3, 1), (100, 2)] {
        let other = grid::run_map(&s, tile, threads);
        assert!(reference == other, "tile {tile}, threads {threads}");
    }
}

fn same_states(a: &Point, b: &Point) -> bool {
    a.signature() == b.signature()
        && a.states.iter().zip(&b.states).all(|(x, y)| {
            (x.shape.energy() - y.shape.energy()).abs() < 1e-9 * (1.0 + x.shape.energy().abs())
        })
}

#[test]
fn continuation_loses_no_stable_state() {
    // the adaptive map against the map that enumerates every point
    for d in [0.3, 0.6] {
        let n = size(41, 13);
        let adaptive = grid::run_map(&spec(d, n, size(8, 4)), 4, 2);
        let every = grid::run_map(&spec(d, n, 1), 4, 2);
        let warm = adaptive
            .iter()
            .filter(|p| p.flags & point::flags::WARM != 0)
            .count();
        assert!(warm >= n, "d={d}: only {warm} continued points");
        for (k, (a, b)) in adaptive.iter().zip(&every).enumerate() {
            assert!(
                same_states(a, b),
                "d={d} point ({}, {}): {:?} vs {:?}",
                k / n,
                k % n,
                a.signature(),
                b.signature()
            );
        }
    }
}

#[test]
fn one_to_three_stable_states_on_the_papers_maps() {
    for d in [0.3, 0.6] {
        let map = grid::run_map(&spec(d, size(65, 9), 8), 4, 2);
        for (k, p) in map.iter().enumerate() {
            assert!(
                (1..=3).contains(&p.states.len()),
                "d={d} point {k}: {} stable states {:?}",
                p.states.len(),
                p.signature()
            );
        }
    }
}

#[test]
fn a_point_alone_is_the_point_of_a_map() {
    // a 1 x 1 grid, a cell of the map and a cold evaluation give the same states
    let s = spec(0.6, size(17, 5), 4);
    let map = grid::run_map(&s, 2, 1);
    let n = s.grid.a.len();
    for (i, j) in [(0, 0), (1, 2), (n - 1, n - 1), (n / 2, 1)] {
        let alone = point::cold(s.grid.ends(i, j).unwrap(), &s.opts);
        assert!(same_states(&alone, &map[i * n + j]), "({i}, {j})");
    }
}
