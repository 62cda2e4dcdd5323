//! The table of `cellc energy --exact`: the energy function against the exact optimum.

use std::fmt::Write as _;

/// The longest duration compared, a multiple of T0: the SOCP solves reliably far beyond it
/// (1e6 s on `examples/one-robot.cell`), stops without a solution at 1e12 s, and its energy
/// (rest at the end pose at the holding power) overflows to infinity at 1e308 s.
pub const MAX_AT_T0: f64 = 1e4;

/// A duration to compare at.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum At {
    /// This many seconds.
    Seconds(f64),
    /// This fraction of T0 (`1.5` for `150%`).
    OfT0(f64),
}

/// The exact optimum at one duration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExactPoint {
    /// The optimum's energy, J.
    pub energy: f64,
    /// Its certified lower bound, J.
    pub lower_bound: f64,
    /// dE/dt_f, J/s.
    pub slope: f64,
    /// The motion's own duration (it rests at its end pose for the rest), s.
    pub motion_duration: f64,
}

/// One duration of the comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct CertifyRow {
    /// Duration t_f, s.
    pub t_f: f64,
    /// The energy function's value E(t_f) by the cell's method, J.
    pub value: f64,
    /// The exact optimum, or why the conic solver gave none.
    pub exact: Result<ExactPoint, String>,
}

/// The comparison for one operation.
#[derive(Debug, Clone, PartialEq)]
pub struct Certified {
    /// T0, s.
    pub t0: f64,
    /// Segments of the exact formulation's grid.
    pub segments: usize,
    /// One row per duration, increasing.
    pub rows: Vec<CertifyRow>,
}

/// The text table of one operation.
pub fn certify_table(name: &str, c: &Certified) -> String {
    let (t0, segments, rows) = (c.t0, c.segments, &c.rows);
    let mut s = String::new();
    let _ = writeln!(s, "{name}: T0 = {t0:.4} s, exact grid {segments} segments");
    let _ = writeln!(
        s,
        "  {:>7} {:>8} {:>10} {:>10} {:>10} {:>8} {:>8} {:>10} {:>8}",
        "t_f/T0", "t_f [s]", "E [J]", "exact [J]", "bound [J]", "E-ex", "gap", "dE/dt", "T* [s]"
    );
    for r in rows {
        match &r.exact {
            Ok(x) if !(x.energy.is_finite() && x.lower_bound.is_finite()) => {
                let _ = writeln!(
                    s,
                    "  {:>7.3} {:>8.4}  the conic solver returned a non-finite energy",
                    r.t_f / t0,
                    r.t_f
                );
            }
            Ok(x) => {
                let pct = |a: f64, b: f64| {
                    if a.is_finite() && b.abs() > 0.0 {
                        format!("{:+.2}%", 100.0 * (a - b) / b.abs())
                    } else {
                        "-".into()
                    }
                };
                let _ = writeln!(
                    s,
                    "  {:>7.3} {:>8.4} {:>10} {:>10.3} {:>10.3} {:>8} {:>8} {:>10.3} {:>8.4}",
                    r.t_f / t0,
                    r.t_f,
                    if r.value.is_finite() {
                        format!("{:.3}", r.value)
                    } else {
                        "-".into()
                    },
                    x.energy,
                    x.lower_bound,
                    pct(r.value, x.energy),
                    pct(x.energy, x.lower_bound),
                    x.slope,
                    x.motion_duration
                );
            }
            Err(e) => {
                let _ = writeln!(s, "  {:>7.3} {:>8.4}  {e}", r.t_f / t0, r.t_f);
            }
        }
    }
    s
}
