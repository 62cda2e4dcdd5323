//! The text, CSV and SVG renderings of energy functions and power profiles (`cellc energy`,
//! `cellc trajectory --plot`; paper Figs. 3 and 4).

use std::fmt::Write as _;

use super::plot::{Dash, LineChart, Series};
use crate::scaling::{self, EnergyCurves};
use crate::trajectory::export::Table;

/// Value of a curve at duration `t` by linear interpolation (`INFINITY` outside or where a
/// neighbour is infeasible).
pub fn at(c: &EnergyCurves, values: &[f64], t: f64) -> f64 {
    scaling::interp_at(&c.durations, values, t)
}

fn num(v: f64, digits: usize) -> String {
    if v.is_finite() {
        format!("{v:.digits$}")
    } else {
        "-".into()
    }
}

/// The terminal table of one operation.
pub fn table(name: &str, c: &EnergyCurves) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{name}: T0 = {:.3} s, holding power {:.1} W (start) / {:.1} W (end)",
        c.t0, c.hold_power_start, c.hold_power_end
    );
    let _ = writeln!(
        s,
        "  {:>8} {:>8} {:>11} {:>11} {:>11} {:>8} {:>8}",
        "t_f/T0", "t_f [s]", "dynamic [J]", "linear [J]", "none [J]", "dyn/none", "lin/none"
    );
    let max = c.durations.last().copied().unwrap_or(c.t0) / c.t0;
    for f in [1.0, 1.1, 1.25, 1.5, 2.0, 3.0, 4.0, 5.0] {
        if f > max + 1e-9 {
            break;
        }
        let t = c.t0 * f;
        let (d, l, n) = (at(c, &c.dynamic, t), at(c, &c.linear, t), at(c, &c.none, t));
        let pct = |x: f64| {
            if x.is_finite() && n > 0.0 {
                format!("{:.1}%", 100.0 * x / n)
            } else {
                "-".into()
            }
        };
        let _ = writeln!(
            s,
            "  {:>8.2} {:>8.3} {:>11} {:>11} {:>11} {:>8} {:>8}",
            f,
            t,
            num(d, 2),
            num(l, 2),
            num(n, 2),
            pct(d),
            pct(l)
        );
    }
    s
}

/// The CSV of several operations' curves: `op,t_f,dynamic,linear,none`.
pub fn to_csv(curves: &[(String, EnergyCurves)]) -> String {
    let mut s = String::from("op,t_f,dynamic,linear,none\n");
    let f = |v: f64| {
        if v.is_finite() {
            format!("{v:.6}")
        } else {
            String::new()
        }
    };
    for (name, c) in curves {
        for i in 0..c.durations.len() {
            let _ = writeln!(
                s,
                "{name},{:.6},{},{},{}",
                c.durations[i],
                f(c.dynamic[i]),
                f(c.linear[i]),
                f(c.none[i])
            );
        }
    }
    s
}

/// The chart of one operation's curves (paper Fig. 4).
pub fn chart(name: &str, c: &EnergyCurves) -> LineChart {
    let pts = |v: &[f64]| c.durations.iter().copied().zip(v.iter().copied()).collect();
    LineChart {
        title: format!("Energy functions of {name}"),
        x_label: "execution time t_f [s]".into(),
        y_label: "energy [J]".into(),
        series: vec![
            Series {
                name: "dynamic scaling".into(),
                points: pts(&c.dynamic),
                dash: Dash::Solid,
            },
            Series {
                name: "linear scaling".into(),
                points: pts(&c.linear),
                dash: Dash::Dotted,
            },
            Series {
                name: "no scaling + holding".into(),
                points: pts(&c.none),
                dash: Dash::Dashed,
            },
        ],
        log_y: false,
    }
}

/// The power profile of a sampled trajectory (paper Fig. 3).
pub fn power_chart(name: &str, table: &Table) -> LineChart {
    LineChart {
        title: format!("Power of {name}"),
        x_label: "time [s]".into(),
        y_label: "input power [W]".into(),
        series: vec![Series {
            name: format!("total power ({:?} regeneration)", table.regeneration).to_lowercase(),
            points: table
                .motion
                .t
                .iter()
                .copied()
                .zip(table.p_total.iter().copied())
                .collect(),
            dash: Dash::Solid,
        }],
        log_y: false,
    }
}
