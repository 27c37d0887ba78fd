//! The kinematic contact line (thesis eq. 2.51): a rigid line y = y_c a small
//! distance on the fold's side of the midline. A medial node that crosses it is
//! put back on it with zero normal velocity (and acceleration), which keeps the
//! fold "attached" to the line while the other forces press it there.

use crate::solver::NewmarkState;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactLine {
    /// Distance of the line from the midline [m] (positive: on the fold's side).
    pub y_c: f64,
}

impl ContactLine {
    /// Projects the nodes with reference y `y0[k]` and y-equation `eq_y[k]` back
    /// onto the line; returns how many are on it.
    pub fn enforce(&self, y0: &[f64], eq_y: &[usize], s: &mut NewmarkState) -> usize {
        let mut on_line = 0;
        for (&y, &e) in y0.iter().zip(eq_y) {
            if y + s.u[e] <= self.y_c {
                s.u[e] = self.y_c - y;
                s.v[e] = 0.0;
                s.a[e] = 0.0;
                on_line += 1;
            }
        }
        on_line
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crossing_nodes_are_put_back_with_zero_velocity() {
        let line = ContactLine { y_c: 1e-5 };
        let y0 = [5e-5, 5e-5];
        let mut s = NewmarkState {
            u: vec![-6e-5, -1e-5],
            v: vec![-0.3, -0.2],
            a: vec![1.0, 2.0],
        };
        let n = line.enforce(&y0, &[0, 1], &mut s);
        assert_eq!(n, 1);
        assert!((y0[0] + s.u[0] - 1e-5).abs() < 1e-18);
        assert_eq!((s.v[0], s.a[0]), (0.0, 0.0));
        assert_eq!(
            (s.u[1], s.v[1], s.a[1]),
            (-1e-5, -0.2, 2.0),
            "a node that did not cross is untouched"
        );
    }
}
