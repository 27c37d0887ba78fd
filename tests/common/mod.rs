//! Shared by the integration tests: the bad profiles of issue 8
//! (tests/hardening.rs: refused at once, with a clear error;
//! tests/profile_memory.rs: refused without allocating), and the comparison of
//! two runs (tests/reduced_fold.rs, tests/fold_3d_time.rs).

#![allow(dead_code)] // each test binary uses its own part

use std::path::{Path, PathBuf};
use vocalfold::geometry::DEFAULT_PROFILE_JSON;
use vocalfold::model::Simulation;
use vocalfold::model_description::vr;

/// A file in the system's temporary folder, unique to this test process.
pub fn temp_path(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("vocalfold-test-{}-{name}", std::process::id()))
}

/// Writes the default profile with its depth replaced by `depth` (in its unit, cm).
pub fn profile_with_depth(depth: &str) -> PathBuf {
    let json = DEFAULT_PROFILE_JSON.replace("\"depth\": 0.9", &format!("\"depth\": {depth}"));
    assert_ne!(
        json, DEFAULT_PROFILE_JSON,
        "the default profile's depth moved"
    );
    let path = temp_path(&format!("depth-{depth}.json"));
    std::fs::write(&path, json).unwrap();
    path
}

/// Makes a FIFO (a named pipe nobody writes to).
#[cfg(unix)]
pub fn fifo(name: &str) -> PathBuf {
    let path = temp_path(name);
    let c = std::ffi::CString::new(path.to_str().unwrap()).unwrap();
    // SAFETY: `c` is a valid NUL-terminated path for the duration of the call.
    let rc = unsafe { libc::mkfifo(c.as_ptr(), 0o600) };
    assert_eq!(rc, 0, "mkfifo {}", path.display());
    path
}

/// The error of initializing with `path` as the profile (which must fail).
pub fn initialize_with_profile(path: &Path) -> String {
    let mut sim = Simulation::new(None);
    sim.set_string(vr::PROFILE_FILE, path.to_str().unwrap())
        .unwrap();
    sim.initialize().unwrap_err().to_string()
}

/// Two runs' output rows (`[Q, A_min, probe u_y, contact force]` per step) equal
/// to 1e-6 of each column's largest value; the first must move (and, with
/// `touching`, have a contact force), so the comparison cannot pass on rest.
pub fn same_run(full: &[[f64; 4]], reduced: &[[f64; 4]], touching: bool) {
    let scale: [f64; 4] =
        std::array::from_fn(|c| full.iter().fold(0.0f64, |m, r| m.max(r[c].abs())));
    assert!(scale[0] > 1e-5, "the folds should move");
    if touching {
        assert!(
            scale[3] > 0.0,
            "the folds touch (contact is in the comparison)"
        );
    }
    assert_eq!(full.len(), reduced.len());
    for (a, b) in full.iter().zip(reduced) {
        for c in 0..4 {
            let tol = 1e-6 * scale[c].max(1e-12);
            assert!(
                (a[c] - b[c]).abs() <= tol,
                "output {c}: {} vs {}",
                a[c],
                b[c]
            );
        }
    }
}

/// Steps an initialized `sim` for `t` seconds in communication steps of `h`,
/// recording `[Q, A_min, right probe u_y, contact force]` after each.
pub fn record(sim: &mut Simulation, t: f64, h: f64) -> Vec<[f64; 4]> {
    let mut rows = Vec::new();
    for _ in 0..(t / h).round() as usize {
        sim.do_step(h).unwrap();
        let o = sim.outputs().unwrap();
        rows.push([o.q, o.a_min, o.probe[1][1], o.contact_force]);
    }
    rows
}

/// The right probe's lateral displacement u_y [m] after each step of 1/44100 s of a
/// full-order run of `stop` s from rest, with the parameters `settings` (value
/// reference, value) and p_sub(t) [Pa] set at the start of each step (a master's
/// input; tests/onset_contact.rs, tests/source_physics.rs).
pub fn right_probe_trace(
    settings: &[(u32, f64)],
    p_sub: impl Fn(f64) -> f64,
    stop: f64,
) -> Vec<f64> {
    let mut sim = Simulation::new(None);
    for &(r, v) in settings {
        sim.set_real(r, v).unwrap();
    }
    sim.set_real(vr::P_SUB, p_sub(0.0)).unwrap();
    sim.initialize().unwrap();
    let h = PROBE_STEP;
    let n = (stop / h) as usize;
    let mut u = Vec::with_capacity(n);
    for k in 0..n {
        sim.set_real(vr::P_SUB, p_sub(k as f64 * h)).unwrap();
        sim.do_step(h).unwrap();
        u.push(sim.get_real(vr::RIGHT_PROBE_UY).unwrap());
    }
    u
}

/// The step of `right_probe_trace` [s].
pub const PROBE_STEP: f64 = 1.0 / 44100.0;

/// Largest minus smallest value.
pub fn peak_to_peak(s: &[f64]) -> f64 {
    s.iter().fold(f64::NEG_INFINITY, |m, v| m.max(*v))
        - s.iter().fold(f64::INFINITY, |m, v| m.min(*v))
}

/// The frequency [Hz] of a trace sampled every `h` s, from its upward crossings of
/// its own mean (first to last crossing).
pub fn crossing_frequency(s: &[f64], h: f64) -> f64 {
    let mean = s.iter().sum::<f64>() / s.len() as f64;
    let ups: Vec<usize> = (1..s.len())
        .filter(|&k| s[k - 1] < mean && s[k] >= mean)
        .collect();
    (ups.len() - 1) as f64 / ((ups[ups.len() - 1] - ups[0]) as f64 * h)
}
