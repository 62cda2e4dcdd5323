//! The table of `cellc energy --exact`: the energy function against the exact optimum.

use std::fmt::Write as _;

use crate::pipeline::Certified;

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
