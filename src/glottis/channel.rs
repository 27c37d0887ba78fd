//! The glottal channel between the two medial surfaces: flow stations and gaps.

use super::ChannelBuffers;

/// y on the segment a–b at `x` (the caller has checked that x lies in its x-range).
fn segment_y(a: [f64; 2], b: [f64; 2], x: f64) -> f64 {
    let (lo, hi) = if a[0] <= b[0] {
        (a[0], b[0])
    } else {
        (b[0], a[0])
    };
    if hi > lo {
        a[1] + (b[1] - a[1]) * (x - a[0]) / (b[0] - a[0])
    } else {
        a[1].min(b[1])
    }
}

/// y of a polyline (ordered by x) at `x`, linear between nodes. Where the
/// deformed surface folds back over itself, the smallest y (the one nearest the
/// midline) is the one the air sees. The definition `add_surface_y` computes in
/// one walk (its test compares the two).
#[cfg(test)]
fn surface_y_at(surface: &[[f64; 2]], x: f64) -> f64 {
    let mut best = f64::INFINITY;
    for w in surface.windows(2) {
        let (a, b) = (w[0], w[1]);
        let (lo, hi) = if a[0] <= b[0] {
            (a[0], b[0])
        } else {
            (b[0], a[0])
        };
        if x < lo || x > hi {
            continue;
        }
        best = best.min(segment_y(a, b, x));
    }
    best
}

/// The maximal runs of consecutive segments along which x never decreases or
/// never increases, as (first segment, one past the last, ascending).
fn monotone_runs(surface: &[[f64; 2]], runs: &mut Vec<(usize, usize, bool)>) {
    runs.clear();
    let segments = surface.len().saturating_sub(1);
    let mut start = 0;
    while start < segments {
        let (mut up, mut down) = (true, true);
        let mut end = start;
        while end < segments {
            let (a, b) = (surface[end][0], surface[end + 1][0]);
            let (u, d) = (up && a <= b, down && a >= b);
            if !(u || d) {
                break;
            }
            (up, down) = (u, d);
            end += 1;
        }
        if end == start {
            // A NaN x orders neither way: a run of its own segment (whose y the
            // min ignores), so that the walk always moves on.
            end = start + 1;
        }
        runs.push((start, end, up));
        start = end;
    }
}

/// For every x of the ascending `xs`, lowers `best` to the y of each segment of
/// the run over it. `segment(i)` gives the run's segments in ascending x (each
/// as its nodes a, b in surface order), consecutive ones sharing a node: one walk,
/// O(log n + m + the stations in its range), over exactly the segments whose
/// x-range holds the station.
fn lower_along_run(
    m: usize,
    segment: impl Fn(usize) -> ([f64; 2], [f64; 2]),
    xs: &[f64],
    best: &mut [f64],
) {
    let lo = |i: usize| {
        let (a, b) = segment(i);
        a[0].min(b[0])
    };
    let hi = |i: usize| {
        let (a, b) = segment(i);
        a[0].max(b[0])
    };
    if m == 0 {
        return;
    }
    // Only the stations inside the run's x-range (a bisection to the first).
    let (run_lo, run_hi) = (lo(0), hi(m - 1));
    let skip = xs.partition_point(|&x| x < run_lo);
    let mut first = 0; // the first segment whose upper end is not left of x
    for (y, &x) in best[skip..].iter_mut().zip(&xs[skip..]) {
        if x > run_hi {
            break;
        }
        while first < m && hi(first) < x {
            first += 1;
        }
        // From `first` on, a segment whose lower end is ≤ x holds x: after the
        // first it starts exactly at x (where its predecessor ends).
        let mut k = first;
        while k < m && lo(k) <= x {
            let (a, b) = segment(k);
            *y = y.min(segment_y(a, b, x));
            k += 1;
        }
    }
}

/// `surface_y_at(surface, x)` added to `out` for every x of the ascending `xs`:
/// the surface cut into runs monotone in x, each walked once, the smallest y of
/// all kept. The same segments as the scan of every segment, each evaluated the
/// same way (bit for bit), in O(n) for a surface that folds back a few times
/// instead of O(n²). `best` and `runs` are work buffers.
fn add_surface_y(
    surface: &[[f64; 2]],
    xs: &[f64],
    out: &mut [f64],
    best: &mut Vec<f64>,
    runs: &mut Vec<(usize, usize, bool)>,
) {
    monotone_runs(surface, runs);
    best.clear();
    best.resize(xs.len(), f64::INFINITY);
    for &(start, end, ascending) in runs.iter() {
        let m = end - start;
        if ascending {
            lower_along_run(
                m,
                |i| (surface[start + i], surface[start + i + 1]),
                xs,
                best,
            );
        } else {
            lower_along_run(m, |i| (surface[end - 1 - i], surface[end - i]), xs, best);
        }
    }
    for (o, b) in out.iter_mut().zip(best.iter()) {
        *o += b;
    }
}

/// x-range of a surface's nodes.
fn x_range(s: &[[f64; 2]]) -> (f64, f64) {
    s.iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p[0]), hi.max(p[0]))
        })
}

/// Whether x never decreases along the surface.
fn ascending(s: &[[f64; 2]]) -> bool {
    s.windows(2).all(|w| w[0][0] <= w[1][0])
}

/// Points closer in x than this are one station.
fn station_tolerance(x0: f64, x1: f64) -> f64 {
    1e-12 * (x1 - x0).abs().max(1e-12)
}

/// Stations (the nodes' x of both folds within their common x-range, sorted)
/// and the gap between the folds at each, into `ch.xs`, `ch.hs`; `left`, `right`
/// give y as distance from the midline.
pub fn glottal_gap(left: &[[f64; 2]], right: &[[f64; 2]], ch: &mut ChannelBuffers) {
    // Mirror-symmetric folds: both node lists are one.
    if crate::solver::same_bits(left.as_flattened(), right.as_flattened()) {
        return mirrored_gap(left, ch);
    }
    let (l0, l1) = x_range(left);
    let (r0, r1) = x_range(right);
    let (x0, x1) = (l0.max(r0), l1.min(r1));
    let inside = |x: &f64| *x >= x0 && *x <= x1;
    let xs = &mut ch.xs;
    xs.clear();
    if ascending(left) && ascending(right) {
        // Both node lists are sorted already: merge them (what the sort would give).
        let (mut a, mut b) = (
            left.iter().map(|p| p[0]).filter(inside).peekable(),
            right.iter().map(|p| p[0]).filter(inside).peekable(),
        );
        loop {
            let take_a = match (a.peek(), b.peek()) {
                (Some(x), Some(y)) => x.total_cmp(y).is_le(),
                (Some(_), None) => true,
                (None, Some(_)) => false,
                (None, None) => break,
            };
            xs.push(if take_a { a.next() } else { b.next() }.expect("peeked"));
        }
    } else {
        xs.extend(left.iter().chain(right).map(|p| p[0]).filter(inside));
        xs.sort_by(f64::total_cmp);
    }
    xs.dedup_by(|a, b| (*a - *b).abs() <= station_tolerance(x0, x1));
    ch.hs.clear();
    ch.hs.resize(xs.len(), 0.0);
    for surface in [left, right] {
        add_surface_y(surface, &ch.xs, &mut ch.hs, &mut ch.best, &mut ch.runs);
    }
}

/// `glottal_gap(surface, surface, ch)`: the channel between two mirror-symmetric
/// folds, whose one node list gives the stations (the merge of two equal lists,
/// deduplicated, gives the same) and whose one surface's y, added twice, the gaps.
/// A caller that knows the folds are mirrored calls it directly.
pub fn mirrored_gap(surface: &[[f64; 2]], ch: &mut ChannelBuffers) {
    let (x0, x1) = x_range(surface);
    let tolerance = station_tolerance(x0, x1);
    let xs = &mut ch.xs;
    xs.clear();
    let n = surface.len();
    if n >= 2 && surface.windows(2).all(|w| w[1][0] - w[0][0] > tolerance) {
        // The usual case, a medial surface whose x rises node by node: the stations
        // are its nodes, and the only segments over node i are the two that meet
        // there. The walk below gives, twice, y_0 at the first node (segment 0 at its
        // own first node), min(segment i−1 at x_i, y_i) inside, and segment n−2 at
        // the last node (no segment starts there): the same values, bit for bit,
        // without the runs and the searches.
        ch.hs.clear();
        for (i, p) in surface.iter().enumerate() {
            xs.push(p[0]);
            let best = match i {
                0 => p[1],
                _ if i == n - 1 => segment_y(surface[i - 1], *p, p[0]),
                _ => segment_y(surface[i - 1], *p, p[0]).min(p[1]),
            };
            ch.hs.push((0.0 + best) + best);
        }
        return;
    }
    xs.extend(
        surface
            .iter()
            .map(|p| p[0])
            .filter(|x| *x >= x0 && *x <= x1),
    );
    if !ascending(surface) {
        xs.sort_by(f64::total_cmp);
    }
    xs.dedup_by(|a, b| (*a - *b).abs() <= tolerance);
    ch.hs.clear();
    ch.hs.resize(xs.len(), 0.0);
    // One surface's y, added twice (the sums of two walks).
    add_surface_y(surface, &ch.xs, &mut ch.hs, &mut ch.best, &mut ch.runs);
    for (h, y) in ch.hs.iter_mut().zip(&ch.best) {
        *h += y;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mirror_symmetric_surfaces_give_the_two_walks_gap_to_the_bit() {
        // A surface that folds back over itself once, as the symmetric pair's two.
        let surface: Vec<[f64; 2]> = (0..23)
            .map(|i| {
                let t = i as f64 / 22.0;
                [
                    1e-3 * (t + 0.15 * (9.0 * t).sin()),
                    2e-4 + 1e-4 * (5.0 * t).cos(),
                ]
            })
            .collect();
        // ... and one whose x never decreases (the merge path of two different lists).
        let ascending: Vec<[f64; 2]> = (0..17)
            .map(|i| [1e-4 * i as f64, 3e-4 - 1e-5 * (i as f64 - 8.0).powi(2)])
            .collect();
        for surface in [surface, ascending] {
            let mut ch = ChannelBuffers::default();
            glottal_gap(&surface, &surface.clone(), &mut ch);
            // The stations of both lists (what the general path makes of two lists).
            let (lo, hi) = surface
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                    (a.min(p[0]), b.max(p[0]))
                });
            let mut xs: Vec<f64> = surface.iter().chain(&surface).map(|p| p[0]).collect();
            xs.sort_by(f64::total_cmp);
            xs.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * (hi - lo).abs().max(1e-12));
            assert_eq!(ch.xs, xs);
            let mut two = vec![0.0; ch.xs.len()];
            let (mut best, mut runs) = (Vec::new(), Vec::new());
            for s in [&surface, &surface] {
                add_surface_y(s, &ch.xs, &mut two, &mut best, &mut runs);
            }
            assert!(ch.xs.len() > 15);
            assert_eq!(ch.hs, two);
        }
    }

    #[test]
    fn gap_of_two_offset_polylines() {
        let left = [[0.0, 1.0], [1.0, 0.5], [2.0, 1.0]];
        let right = [[0.5, 0.2], [2.5, 0.2]];
        let mut ch = ChannelBuffers::default();
        glottal_gap(&left, &right, &mut ch);
        assert_eq!(ch.xs, vec![0.5, 1.0, 2.0]);
        assert_eq!(ch.hs, vec![0.75 + 0.2, 0.5 + 0.2, 1.0 + 0.2]);
    }

    /// The definition: every node x of both folds in the common range, sorted and
    /// deduplicated, and at each the nearest-to-midline y of every segment over it.
    fn gap_by_definition(left: &[[f64; 2]], right: &[[f64; 2]]) -> (Vec<f64>, Vec<f64>) {
        let lo = |s: &[[f64; 2]]| s.iter().map(|p| p[0]).fold(f64::INFINITY, f64::min);
        let hi = |s: &[[f64; 2]]| s.iter().map(|p| p[0]).fold(f64::NEG_INFINITY, f64::max);
        let (x0, x1) = (lo(left).max(lo(right)), hi(left).min(hi(right)));
        let mut xs: Vec<f64> = left
            .iter()
            .chain(right)
            .map(|p| p[0])
            .filter(|&x| x >= x0 && x <= x1)
            .collect();
        xs.sort_by(f64::total_cmp);
        xs.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * (x1 - x0).abs().max(1e-12));
        let hs = xs
            .iter()
            .map(|&x| surface_y_at(left, x) + surface_y_at(right, x))
            .collect();
        (xs, hs)
    }

    #[test]
    fn the_walk_along_the_surfaces_repeats_the_definition_bit_for_bit() {
        // Deformed medial surfaces: jittered x (shared nodes, a vertical segment,
        // offset ranges) and, last, one that folds back over itself.
        let surface = |n: usize, shift: f64, seed: f64| -> Vec<[f64; 2]> {
            (0..n)
                .map(|i| {
                    let t = i as f64 / (n - 1) as f64;
                    let x = shift + 4.5e-3 * t + 4e-5 * (seed * (i as f64 + 1.0)).sin();
                    [x, 2e-4 + 1e-4 * (7.0 * t + seed).cos()]
                })
                .collect()
        };
        let mut cases = vec![];
        for k in 0..20 {
            let mut l = surface(17, 0.0, 1.3 + k as f64);
            let r: Vec<[f64; 2]> = surface(17 + k % 3, 1e-4 * (k % 4) as f64, 0.7 * k as f64);
            if k % 5 == 0 {
                l[6][0] = l[5][0]; // a vertical segment
            }
            if k % 3 == 0 {
                l[9][0] = r[9][0]; // a station both folds share
            }
            cases.push((l, r));
        }
        // Surfaces that fold back: once, twice, and one reversed end to end.
        let (mut folded, r) = cases[3].clone();
        folded[8][0] = folded[6][0] - 1e-5;
        cases.push((folded.clone(), r.clone()));
        folded[13][0] = folded[11][0] - 3e-5;
        cases.push((r.clone(), folded));
        let reversed: Vec<[f64; 2]> = cases[5].0.iter().rev().copied().collect();
        cases.push((reversed, r));
        // Jitter larger than the node spacing: x reverses every few nodes.
        for k in 0..10 {
            let rough = |seed: f64| -> Vec<[f64; 2]> {
                (0..33)
                    .map(|i| {
                        let t = i as f64 / 32.0;
                        let x = 4.5e-3 * t + 3e-4 * (seed * (i * i) as f64).sin();
                        [x, 2e-4 + 1e-4 * (5.0 * t + seed).cos()]
                    })
                    .collect()
            };
            cases.push((rough(0.3 + k as f64), rough(1.7 * k as f64 + 0.1)));
        }
        let mut ch = ChannelBuffers::default();
        // A NaN node (a state gone bad): the gaps come back, as the scan's would.
        let (mut bad, r) = cases[0].clone();
        bad[4][0] = f64::NAN;
        glottal_gap(&bad, &r, &mut ch);
        assert_eq!(ch.xs.len(), ch.hs.len());
        for (l, r) in &cases {
            glottal_gap(l, r, &mut ch);
            let (x_ref, h_ref) = gap_by_definition(l, r);
            assert_eq!(ch.xs, x_ref);
            assert_eq!(
                ch.hs.iter().map(|h| h.to_bits()).collect::<Vec<_>>(),
                h_ref.iter().map(|h| h.to_bits()).collect::<Vec<_>>()
            );
        }
    }
}
