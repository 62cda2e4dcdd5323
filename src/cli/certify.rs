//! `cellc energy FILE --op R.OP --exact [--at T,…]`: the energy function against the exact
//! optimum of the convex formulation ([`cellc::certify`]), one table per operation
//! ([`cellc::report::certify`]).

use super::out;
use super::{CliError, CmdResult};
use cellc::model::{Cell, DpGrid, OpId};
use cellc::{At, PipelineError};

/// `--at`: seconds (`0.8s`, `750ms`) or a percentage of T0 (`150%`).
fn parse_at(text: &str) -> Result<At, CliError> {
    let t = text.trim();
    let at = if let Some(pct) = t.strip_suffix('%') {
        pct.trim()
            .parse::<f64>()
            .map(|p| At::OfT0(p / 100.0))
            .map_err(|_| format!("`{text}` is not a percentage of T0"))
    } else {
        super::args::parse_period(t).map(At::Seconds)
    };
    at.map_err(CliError::Usage)
}

/// `cellc energy --exact`: the report for the chosen operations.
pub fn run(cell: &Cell, ops: &[OpId], grid: DpGrid, at: &[String]) -> CmdResult {
    let at = at
        .iter()
        .map(|t| parse_at(t))
        .collect::<Result<Vec<_>, _>>()?;
    for &op in ops {
        let name = cell.op(op).qualified_name();
        let c = cellc::certify(cell, op, grid, &at).map_err(|e| match e {
            PipelineError::Usage(m) => CliError::Usage(format!("--at {m}")),
            PipelineError::Exact { .. } => CliError::message(e.to_string()),
            e => CliError::diagnostics(&cell.sources, &e.diagnostics(cell)),
        })?;
        out::print(&cellc::report::certify::certify_table(&name, &c))?;
    }
    Ok(())
}
