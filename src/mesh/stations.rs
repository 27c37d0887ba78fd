//! Mesh stations along one axis (the section's columns in x, the 3D fold's
//! node levels in z): uniform at the base size, or refined to a finer uniform
//! spacing over an interval (a polyp's footprint) and graded back to the base
//! size, each graded interval 1.5× the previous one; where the grading meets
//! the uniform fill neighbours may differ by up to 2× (tested below).

/// Growth ratio of neighbouring intervals in the graded zone.
pub const GRADING_RATIO: f64 = 1.5;

/// A refined interval [from, to] with spacing `spacing` [m], uniform, or
/// `cosine`: the stations from + (to − from)(1 − cos(πk/n))/2, k = 0..n, n the
/// interval count of the uniform spacing (dense at the ends, where a
/// semi-ellipse's √ is steep: its inscribed polygon loses only ≈ π²/(6n²) of
/// the area). Stations outside [lo, hi] are dropped.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Refinement {
    pub from: f64,
    pub to: f64,
    pub spacing: f64,
    pub cosine: bool,
}

/// Stations from `lo` to `hi` (both included, strictly increasing) at about
/// `base` spacing, with `refine` (clipped to [lo, hi]) at its own spacing.
pub fn stations(lo: f64, hi: f64, base: f64, refine: Option<Refinement>) -> Vec<f64> {
    assert!(hi > lo && base > 0.0);
    let uniform = |a: f64, b: f64, s: f64| -> Vec<f64> {
        let n = ((b - a) / s - 1e-9).ceil().max(1.0) as usize;
        (0..=n).map(|i| a + (b - a) * i as f64 / n as f64).collect()
    };
    let Some(r) = refine else {
        return uniform(lo, hi, base);
    };
    let (mut a, mut b) = (r.from.max(lo), r.to.min(hi));
    // A zone that ends within half a spacing of an end is taken to the end, so
    // that no sliver interval is left between them.
    if a - lo < 0.5 * r.spacing {
        a = lo;
    }
    if hi - b < 0.5 * r.spacing {
        b = hi;
    }
    // A zone clipped to less than one spacing is widened to one (inside [lo, hi]).
    if b - a < r.spacing {
        if a == lo {
            b = (a + r.spacing).min(hi);
        } else {
            a = (b - r.spacing).max(lo);
        }
    }
    if b <= a || r.spacing >= base {
        return uniform(lo, hi, base);
    }
    let mut inner = if r.cosine {
        let n = ((r.to - r.from) / r.spacing).round().max(2.0) as usize;
        let mut v: Vec<f64> = (0..=n)
            .map(|k| {
                let t = (1.0 - (std::f64::consts::PI * k as f64 / n as f64).cos()) / 2.0;
                r.from + (r.to - r.from) * t
            })
            // Inside the zone; near an end that was clipped or snapped, not
            // closer than a quarter spacing (a sliver). At a native end the
            // cosine law's own small first interval is kept: it resolves the √.
            .filter(|&x| {
                let gap = |end: f64, native: f64| {
                    if end == native {
                        0.0
                    } else {
                        0.25 * r.spacing
                    }
                };
                x > a + gap(a, r.from) && x < b - gap(b, r.to)
            })
            .collect();
        v.insert(0, a);
        v.push(b);
        v
    } else {
        uniform(a, b, r.spacing)
    };
    // The grading starts from the refined zone's end intervals.
    let s_lo = inner[1] - inner[0];
    let s_hi = inner[inner.len() - 1] - inner[inner.len() - 2];
    // Graded steps from the refined zone out to the end `end`, then uniform.
    let grade = |start: f64, end: f64, s: f64| -> Vec<f64> {
        let dir = (end - start).signum();
        let mut out = Vec::new();
        let (mut pos, mut step) = (start, s);
        loop {
            step = (step * GRADING_RATIO).min(base);
            let left = (end - pos).abs();
            if left <= 1e-12 {
                break;
            }
            if step >= base || left <= step * (1.0 + 0.5 * GRADING_RATIO) {
                // Fill what is left uniformly with steps no longer than `step`.
                let n = (left / step - 1e-9).ceil().max(1.0) as usize;
                out.extend((1..=n).map(|i| pos + dir * left * i as f64 / n as f64));
                break;
            }
            pos += dir * step;
            out.push(pos);
        }
        out
    };
    let mut before = grade(a, lo, s_lo);
    before.reverse();
    let after = grade(b, hi, s_hi);
    before.append(&mut inner);
    before.extend(after);
    // The ends exactly (the fill's arithmetic may land a rounding error off).
    let tol = 1e-9 * (hi - lo);
    before.retain(|&x| x > lo + tol && x < hi - tol);
    before.insert(0, lo);
    before.push(hi);
    before
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check(v: &[f64], lo: f64, hi: f64, base: f64) {
        assert_eq!(v[0], lo);
        assert!((v[v.len() - 1] - hi).abs() < 1e-15);
        let steps: Vec<f64> = v.windows(2).map(|w| w[1] - w[0]).collect();
        assert!(steps.iter().all(|&s| s > 0.0 && s <= base * (1.0 + 1e-9)));
        for w in steps.windows(2) {
            let ratio = w[1].max(w[0]) / w[1].min(w[0]);
            assert!(ratio <= 2.0 * (1.0 + 1e-9), "{steps:?}");
        }
    }

    #[test]
    fn no_sliver_and_exact_ends_over_a_sweep_of_zones() {
        // Zones ending just inside, on and just past the ends, at many spacings.
        for i in 0..400 {
            let from = -0.3 + 1.2 * (i as f64 * 0.618_033_988_75).fract();
            let width = 0.02 + 0.5 * (i as f64 * 0.414_213_562_37).fract();
            let spacing = width / (4 + i % 13) as f64;
            let r = Refinement {
                from,
                to: from + width,
                spacing,
                cosine: false,
            };
            let v = stations(0.0, 0.5, 0.1, Some(r));
            assert_eq!(v[0], 0.0);
            assert_eq!(v[v.len() - 1], 0.5);
            let smallest = v
                .windows(2)
                .map(|w| w[1] - w[0])
                .fold(f64::INFINITY, f64::min);
            assert!(
                smallest > 0.4 * spacing.min(0.1),
                "zone {r:?}: interval {smallest}"
            );
            check(&v, 0.0, 0.5, 0.1);
        }
    }

    #[test]
    fn uniform_without_refinement() {
        let v = stations(0.0, 1.0, 0.3, None);
        assert_eq!(v.len(), 5);
        check(&v, 0.0, 1.0, 0.3);
    }

    #[test]
    fn refined_interval_is_uniform_and_hits_its_ends() {
        let r = Refinement {
            from: 0.4,
            to: 0.5,
            spacing: 0.01,
            cosine: false,
        };
        let v = stations(0.0, 1.0, 0.1, Some(r));
        check(&v, 0.0, 1.0, 0.1);
        let i = v.iter().position(|&x| (x - 0.4).abs() < 1e-12).unwrap();
        let j = v.iter().position(|&x| (x - 0.5).abs() < 1e-12).unwrap();
        assert_eq!(j - i, 10);
        // Clipped at an end.
        let r = Refinement {
            from: -0.2,
            to: 0.2,
            spacing: 0.02,
            cosine: false,
        };
        let v = stations(0.0, 1.0, 0.1, Some(r));
        check(&v, 0.0, 1.0, 0.1);
        assert!((v[10] - 0.2).abs() < 1e-12);
        // Cosine: dense at the ends, the ends hit.
        let r = Refinement {
            from: 0.4,
            to: 0.6,
            spacing: 0.02,
            cosine: true,
        };
        let v = stations(0.0, 1.0, 0.1, Some(r));
        let i = v.iter().position(|&x| (x - 0.4).abs() < 1e-12).unwrap();
        // The graded zones keep the ratio; inside, the cosine law sets it.
        check(&v[..=i + 1], 0.0, v[i + 1], 0.1);
        assert!(v.windows(2).all(|w| w[1] > w[0]));
        assert!(v[i + 1] - v[i] < 0.25 * (v[i + 6] - v[i + 5]));
        assert!((v[i + 10] - 0.6).abs() < 1e-12);
    }
}
