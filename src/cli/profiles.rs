//! `cellc profiles FILE --op NAME [--factors 1,1.75,2.75] [--scaling dynamic|linear]
//! [--plot power.svg] [--csv]`: an operation's power profile at several durations, as
//! multiples of its time-optimal T0, in one chart (paper Fig. 3).
//!
//! In: a .cell file, one motion operation, the duration factors, the DP grid (the cell's, or
//! overrides). Out: per factor, the traced trajectory's duration, the energy the DP predicts and
//! the energy recomputed from the samples (RNEA and eq. 7, `scaling::trace`); with `--plot`, an
//! SVG of total motor power against time, one line per factor; with `--csv`, the profiles as
//! `factor,t,p_total` rows instead of the table.

use super::energy::{GridArgs, ScalingArg};
use super::{CliError, CmdResult};
use cellc::report::plot::{Dash, LineChart, Series};
use cellc::scaling::{self, trace::Strategy};
use std::fmt::Write as _;
use std::path::PathBuf;

/// Arguments of `cellc profiles`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file.
    pub file: PathBuf,
    /// The operation (`robot.op`, or `op` when unique).
    #[arg(long)]
    pub op: String,
    /// Durations as multiples of T0, each at least 1.
    #[arg(long, value_delimiter = ',', default_value = "1,1.75,2.75")]
    pub factors: Vec<f64>,
    /// How to stretch the motion (`exact` is not offered here).
    #[arg(long, value_enum, default_value = "dynamic")]
    pub scaling: ScalingArg,
    /// Write the chart as SVG.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print the profiles as CSV (`factor,t,p_total`) instead of the table.
    #[arg(long)]
    pub csv: bool,
    /// DP grid overrides.
    #[command(flatten)]
    pub grid: GridArgs,
}

/// One traced profile.
struct Profile {
    factor: f64,
    traced: scaling::trace::Traced,
}

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    let strategy = match args.scaling {
        ScalingArg::Dynamic => Strategy::Dynamic,
        ScalingArg::Linear => Strategy::Linear,
        ScalingArg::Exact => {
            return Err(CliError::Usage(
                "`profiles` traces the DP or linear scaling; use `cellc trajectory --scaling exact` for the exact optimum".into(),
            ));
        }
    };
    if let Some(f) = args.factors.iter().find(|f| !(f.is_finite() && **f >= 1.0)) {
        return Err(CliError::Usage(format!(
            "--factors: {f} is not a multiple of T0 of at least 1"
        )));
    }
    let mut cell = super::load_cell(&args.file)?;
    let grid = args.grid.apply(cell.settings.dp)?;
    cell.settings.energy_method = args.grid.method(cell.settings.energy_method);
    let op = super::find_op(&cell, &args.op)?;
    let name = cell.op(op).qualified_name();
    let diag =
        |e: scaling::ScalingError| CliError::diagnostics(&cell.sources, &[e.diagnostic(&cell, op)]);
    let max = grid.stretch;
    if let Some(f) = args.factors.iter().find(|f| **f > max + 1e-9) {
        return Err(CliError::Usage(format!(
            "--factors: {f} is beyond the DP's range (stretch {max})"
        )));
    }
    let s = scaling::OperationScaling::new(&cell, op, grid).map_err(diag)?;
    let period = cell.settings.controller_period;
    let mut profiles = Vec::with_capacity(args.factors.len());
    for &factor in &args.factors {
        let traced = scaling::trace::trace(&s, factor * s.t0(), strategy, period).map_err(diag)?;
        profiles.push(Profile { factor, traced });
    }
    if let Some(path) = &args.plot {
        let svg = chart(&name, args.scaling, &profiles).to_svg();
        cellc::report::write_atomic(path, svg.as_bytes())
            .map_err(|e| CliError::message(format!("cannot write `{}`: {e}", path.display())))?;
    }
    if args.csv {
        super::out::print(&csv(&profiles))?;
    } else {
        super::out::print(&table(&name, s.t0(), &profiles))?;
    }
    Ok(())
}

fn table(name: &str, t0: f64, profiles: &[Profile]) -> String {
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

fn csv(profiles: &[Profile]) -> String {
    let mut s = String::from("factor,t,p_total\n");
    for p in profiles {
        let table = &p.traced.table;
        for (t, w) in table.motion.t.iter().zip(&table.p_total) {
            let _ = writeln!(s, "{},{t:.6},{w:.6}", p.factor);
        }
    }
    s
}

fn chart(name: &str, scaling: ScalingArg, profiles: &[Profile]) -> LineChart {
    // The paper's Fig. 3: dotted the time-optimal, then solid and dashed.
    let dashes = [Dash::Dotted, Dash::Solid, Dash::Dashed];
    let kind = match scaling {
        ScalingArg::Linear => "linear scaling",
        _ => "dynamic scaling",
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
