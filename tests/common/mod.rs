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
