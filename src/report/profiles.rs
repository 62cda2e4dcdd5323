//! The renderings of `cellc profiles` (paper Fig. 3): a table, CSV and a chart of the power
//! profiles of one operation at several durations.

use std::fmt::Write as _;

use super::plot::{Dash, LineChart, Series};
use crate::scaling::trace::Traced;

/// One traced profile.
#[derive(Debug, Clone)]
pub struct Profile {
    /// t_f / T0.
    pub factor: f64,
    /// The trajectory at `factor · T0` and its energies.
    pub traced: Traced,
}

/// The table: per factor, the duration, the predicted and recomputed energies, the peak.
pub fn profiles_table(name: &str, t0: f64, profiles: &[Profile]) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{name}: T0 = {t0:.3} s");
    let _ = writeln!(
        s,
        "  {:>6} {:>9} {:>12} {:>14} {:>8} {:>11}",
        "t_f/T0", "t_f [s]", "predicted [J]", "recomputed [J]", "diff", "peak [W]"
    );
    for p in profiles {
        let t = &p.traced;
        let peak = t.table.p_total.iter().copied().fold(f64::NAN, f64::max);
        let _ = writeln!(
            s,
            "  {:>6.2} {:>9.3} {:>12.2} {:>14.2} {:>7.2}% {:>11.1}",
            p.factor,
            t.duration,
            t.predicted,
            t.energy,
            100.0 * t.rel_diff,
            peak
        );
    }
    s
}

/// The profiles as `factor,t,p_total` rows.
pub fn profiles_csv(profiles: &[Profile]) -> String {
    let mut s = String::from("factor,t,p_total\n");
    for p in profiles {
        let table = &p.traced.table;
        for (t, w) in table.motion.t.iter().zip(&table.p_total) {
            let _ = writeln!(s, "{},{t:.6},{w:.6}", p.factor);
        }
    }
    s
}

/// The chart (paper Fig. 3): total power against time, one line per factor.
pub fn profiles_chart(name: &str, linear: bool, profiles: &[Profile]) -> LineChart {
    // The paper's Fig. 3: dotted the time-optimal, then solid and dashed.
    let dashes = [Dash::Dotted, Dash::Solid, Dash::Dashed];
    let kind = if linear {
        "linear scaling"
    } else {
        "dynamic scaling"
    };
    LineChart {
        title: format!("Power of {name} ({kind})"),
        x_label: "time [s]".into(),
        y_label: "input power [W]".into(),
        series: profiles
            .iter()
            .enumerate()
            .map(|(i, p)| Series {
                name: format!("t_f = {:.2} T0 ({:.2} s)", p.factor, p.traced.duration),
                points: (p.traced.table.motion.t.iter().copied())
                    .zip(p.traced.table.p_total.iter().copied())
                    .collect(),
                dash: dashes[i % dashes.len()],
            })
            .collect(),
        log_y: false,
    }
}
