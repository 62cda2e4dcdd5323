//! The built-in robot catalogue: names, joint counts and position limits.
//!
//! A leaf module: lowering checks names and poses against it without building a dynamics
//! model, and `dynamics::builtin` builds the models from the same limits.
//!
//! In: a model name. Out: its joint count and position limits (radians), or `None`.

use std::f64::consts::PI;

/// Names of the built-in robot models.
pub const BUILTIN_NAMES: &[&str] = &["puma560", "ur10"];

/// Number of joints of a built-in robot, or `None` for an unknown name.
pub fn builtin_dof(name: &str) -> Option<usize> {
    builtin_position_limits(name).map(|l| l.len())
}

/// Position limits of a built-in robot's joints, rad (chosen; see `docs/dynamics.md`).
pub fn builtin_position_limits(name: &str) -> Option<[(f64, f64); 6]> {
    let deg = PI / 180.0;
    let two_pi = 2.0 * PI;
    match name {
        "puma560" => Some(
            [
                (-160.0, 160.0),
                (-45.0, 225.0),
                (-225.0, 45.0),
                (-110.0, 170.0),
                (-100.0, 100.0),
                (-266.0, 266.0),
            ]
            .map(|(lo, hi)| (lo * deg, hi * deg)),
        ),
        "ur10" => Some([
            (-two_pi, two_pi),
            (-two_pi, two_pi),
            (-PI, PI),
            (-two_pi, two_pi),
            (-two_pi, two_pi),
            (-two_pi, two_pi),
        ]),
        _ => None,
    }
}
