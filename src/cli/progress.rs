//! Progress on stderr for the long-running commands.
//!
//! In: a length and a label. Out: an indicatif bar on stderr, or nothing when stderr is not a
//! terminal. The library reports progress through plain callbacks
//! ([`cellc::cell_energy`]); this is where they meet the terminal.

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressStyle};

/// A progress bar on stderr (hidden when stderr is not a terminal or `show` is false).
pub fn progress_bar(show: bool, len: u64, what: &str) -> Option<ProgressBar> {
    if !show || !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = ProgressBar::new(len);
    if let Ok(style) = ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} ({elapsed})") {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(what.to_string());
    Some(bar)
}

/// Runs `f` with a tick that advances a bar counting the motions of `cell` (shown when `show`
/// and stderr is a terminal): the library's progress callback for its energy functions.
pub fn with_motion_bar<T>(
    cell: &cellc::model::Cell,
    show: bool,
    f: impl FnOnce(&(dyn Fn() + Sync)) -> T,
) -> T {
    let motions = cell
        .operations
        .iter()
        .filter(|o| matches!(o.kind, cellc::model::OperationKind::Move(_)))
        .count();
    let bar = progress_bar(show, motions as u64, "energy functions");
    let tick = || {
        if let Some(b) = &bar {
            b.inc(1);
        }
    };
    let result = f(&tick);
    if let Some(b) = &bar {
        b.finish_and_clear();
    }
    result
}

/// The energy functions of every motion of `cell` on `grid` ([`cellc::cell_energy_with`]),
/// with a bar counting the motions when `show` and stderr is a terminal.
pub fn cell_energy(
    cell: &cellc::model::Cell,
    grid: cellc::model::DpGrid,
    show: bool,
) -> Result<Vec<Option<cellc::EnergyCurves>>, super::CliError> {
    with_motion_bar(cell, show, |tick| cellc::cell_energy_with(cell, grid, tick))
        .map_err(|(op, e)| super::CliError::diagnostics(&cell.sources, &[e.diagnostic(cell, op)]))
}

/// A live line on stderr for an anytime solve (hidden when stderr is not a terminal): the
/// incumbent, the bound, the gap and the elapsed time, updated at each trace point.
pub fn anytime_line(label: &str) -> Option<ProgressBar> {
    if !std::io::stderr().is_terminal() {
        return None;
    }
    let bar = ProgressBar::new_spinner();
    if let Ok(style) = ProgressStyle::with_template("{spinner} {prefix}: {msg} ({elapsed})") {
        bar.set_style(style);
    }
    bar.set_prefix(label.to_string());
    bar.set_message("bounds");
    bar.enable_steady_tick(std::time::Duration::from_millis(200));
    Some(bar)
}

/// The line's text at trace point `p`.
pub fn anytime_message(p: &cellc::TracePoint) -> String {
    let gap = cellc::gap(p.objective, p.bound);
    if p.objective.is_finite() {
        format!(
            "incumbent {:.2} J, bound {:.2} J, gap {:.3} %",
            p.objective,
            p.bound,
            100.0 * gap
        )
    } else {
        format!("no schedule yet, bound {:.2} J", p.bound)
    }
}
