//! `cellc energy FILE [--op NAME] [--csv|--json] [--plot energy.svg]`: energy functions of
//! motion operations — dynamic scaling E*(t_f), linear scaling and no scaling (paper Fig. 4).
//!
//! In: a .cell file, optionally one operation and DP grid overrides. Out: on stdout a table per
//! operation (T0, E at selected multiples of T0, savings), or the whole curves as CSV
//! (`op,t_f,dynamic,linear,none`) or JSON (`report::energy::EnergyDoc`); with `--plot`, an SVG
//! chart per operation.

use super::out;
use super::{CliError, CmdResult};
use cellc::model::{DpGrid, EnergyMethod, OpId};
use cellc::report::energy_table as energy_report;
use cellc::{EnergyCurves, OperationScaling};
use std::path::{Path, PathBuf};

/// DP grid overrides shared by `energy`, `study` and `trajectory --duration`.
#[derive(Debug, Clone, Default, clap::Args)]
pub struct GridArgs {
    /// Steps along tau (N_tau).
    #[arg(long = "n-tau")]
    pub n_tau: Option<usize>,
    /// Grid points along nu (N_nu).
    #[arg(long = "n-nu")]
    pub n_nu: Option<usize>,
    /// Grid points along t_f (N_t).
    #[arg(long = "n-t")]
    pub n_t: Option<usize>,
    /// Longest duration as a multiple of T0.
    #[arg(long)]
    pub stretch: Option<f64>,
    /// Finer DP runs near T0 (0: the single run of the paper)
    #[arg(long)]
    pub refine: Option<usize>,
    /// How the dynamic energy functions are computed: `dp` (the paper's DP on the grid
    /// above) or `exact` (exact points of the convex formulation; default: the cell's
    /// `energy_method`)
    #[arg(long, value_enum)]
    pub method: Option<MethodArg>,
}

/// `--method`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum MethodArg {
    /// The DP over time scalings.
    Dp,
    /// The exact optimum's points (banded barrier method).
    Exact,
}

impl GridArgs {
    /// The method: the flag's, or `base` (the cell's).
    pub fn method(&self, base: EnergyMethod) -> EnergyMethod {
        match self.method {
            Some(MethodArg::Dp) => EnergyMethod::Dp,
            Some(MethodArg::Exact) => EnergyMethod::Exact,
            None => base,
        }
    }
}

impl GridArgs {
    /// The cell's grid with the overrides applied, checked.
    pub fn apply(&self, base: DpGrid) -> Result<DpGrid, CliError> {
        let g = DpGrid {
            n_tau: self.n_tau.unwrap_or(base.n_tau),
            n_nu: self.n_nu.unwrap_or(base.n_nu),
            n_t: self.n_t.unwrap_or(base.n_t),
            stretch: self.stretch.unwrap_or(base.stretch),
            refine: self.refine.unwrap_or(base.refine),
            nu_grading: base.nu_grading,
        };
        g.check().map_err(CliError::Usage)?;
        Ok(g)
    }
}

/// Arguments of `cellc energy`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The .cell file.
    pub file: PathBuf,
    /// Only this operation (`robot.op`, or `op` when unique).
    #[arg(long)]
    pub op: Option<String>,
    /// Print the curves as CSV.
    #[arg(long, conflicts_with = "json")]
    pub csv: bool,
    /// Print the curves as JSON.
    #[arg(long)]
    pub json: bool,
    /// Write an SVG chart (one file per operation when there are several:
    /// `energy.robot.op.svg`).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Compare the DP with the exact optimum of the convex formulation (an SOCP per
    /// duration): at the scheduler's breakpoints and at every `--at`.
    #[arg(long, conflicts_with_all = ["csv", "json", "plot"])]
    pub exact: bool,
    /// Durations for `--exact`, in seconds (`0.8s`, `750ms`) or percent of T0 (`150%`), at
    /// most 10⁴ × T0.
    #[arg(long, value_delimiter = ',', requires = "exact")]
    pub at: Vec<String>,
    /// DP grid overrides.
    #[command(flatten)]
    pub grid: GridArgs,
}

/// `energy.svg` → `energy.robot.op.svg`.
pub fn per_op_path(path: &Path, name: &str) -> PathBuf {
    let stem = path
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "energy".into());
    let ext = path
        .extension()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "svg".into());
    path.with_file_name(format!("{stem}.{name}.{ext}"))
}

fn write(path: &Path, text: &str) -> CmdResult {
    cellc::report::write_atomic(path, text.as_bytes())
        .map_err(|e| CliError::message(format!("cannot write `{}`: {e}", path.display())))
}

/// Runs the command.
pub fn run(args: &Args) -> CmdResult {
    if let Some(p) = &args.plot {
        super::outdir::check_file(p)?;
    }
    let mut cell = super::load_cell(&args.file)?;
    let grid = args.grid.apply(cell.settings.dp)?;
    cell.settings.energy_method = args.grid.method(cell.settings.energy_method);
    if args.exact {
        let ops: Vec<OpId> = match &args.op {
            Some(name) => vec![super::find_op(&cell, name)?],
            None => (0..cell.operations.len())
                .map(OpId)
                .filter(|&o| matches!(cell.op(o).kind, cellc::model::OperationKind::Move(_)))
                .collect(),
        };
        return super::certify::run(&cell, &ops, grid, &args.at);
    }
    let curves: Vec<(String, EnergyCurves)> = match &args.op {
        Some(name) => {
            let op = super::find_op(&cell, name)?;
            let s = OperationScaling::new(&cell, op, grid)
                .map_err(|e| CliError::diagnostics(&cell.sources, &[e.diagnostic(&cell, op)]))?;
            let c = s
                .curves()
                .map_err(|e| CliError::diagnostics(&cell.sources, &[e.diagnostic(&cell, op)]))?;
            vec![(cell.op(op).qualified_name(), c)]
        }
        None => {
            let all = super::progress::cell_energy(&cell, grid, true)?;
            all.into_iter()
                .enumerate()
                .filter_map(|(i, c)| c.map(|c| (cell.operations[i].qualified_name(), c)))
                .collect()
        }
    };
    if curves.is_empty() {
        return Err(CliError::message(format!(
            "{} has no motion operation",
            cell.name
        )));
    }
    if args.json {
        let doc =
            cellc::report::energy::EnergyDoc::new(&curves, &grid, cell.settings.energy_method);
        let text = doc
            .to_json()
            .map_err(|e| CliError::message(format!("energy JSON: {e}")))?;
        out::print(&text)?;
    } else if args.csv {
        out::print(&energy_report::to_csv(&curves))?;
    } else {
        let head = match cell.settings.energy_method {
            EnergyMethod::Dp => format!(
                "DP grid: N_tau = {}, N_nu = {}, N_t = {}, stretch = {}, refine = {}",
                grid.n_tau, grid.n_nu, grid.n_t, grid.stretch, grid.refine
            ),
            EnergyMethod::Exact => format!(
                "exact method: points of the convex formulation (barrier method), stretch = {}",
                grid.stretch
            ),
        };
        out::println(&head)?;
        for (name, c) in &curves {
            out::print(&energy_report::table(name, c))?;
        }
    }
    if let Some(path) = &args.plot {
        if curves.len() == 1 {
            write(
                path,
                &energy_report::chart(&curves[0].0, &curves[0].1).to_svg(),
            )?;
        } else {
            for (name, c) in &curves {
                write(
                    &per_op_path(path, name),
                    &energy_report::chart(name, c).to_svg(),
                )?;
            }
        }
    }
    Ok(())
}

/// `--scaling` of `cellc trajectory --duration`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ScalingArg {
    /// Energy-optimal dynamic time scaling by the cell's method (`--method`; default: the
    /// exact method).
    Dynamic,
    /// Uniform stretching of the time-optimal trajectory.
    Linear,
    /// The exact optimum of the convex formulation at this one duration (an SOCP solved by
    /// Clarabel; `scaling::exact::clarabel`).
    Exact,
}

/// Writes the power profile chart of `table` to `path`.
pub fn write_power_plot(path: &Path, name: &str, table: &cellc::Table) -> CmdResult {
    write(path, &energy_report::power_chart(name, table).to_svg())
}
