//! The hostile-input harness shared by the deterministic replay (`tests/reliability.rs`) and
//! the cargo-fuzz targets (`fuzz/fuzz_targets/`): mutants of a cell's text, the front end on
//! one text, and a bounded energy + solve on a cell that lowers.

// Each user (a test, a fuzz target) uses some of these.
#![allow(dead_code)]

use cellc::model::{Cell, DpGrid, OperationKind, Scaling};
use cellc::{Inputs, ScheduleOptions};

/// What the front end made of a text.
pub enum Front {
    /// It lowered.
    Cell(Box<Cell>),
    /// It did not, with at least one diagnostic pointing into the sources.
    Rejected,
}

/// Parses, lowers and formats `text` (named `name`, its includes and files read relative to
/// it). `Err` when a rejection has no positioned diagnostic.
pub fn front(name: &str, text: &str) -> Result<Front, String> {
    let _ = cellc::format_cell(text, cellc::FileId(0));
    match cellc::load_str(name, text) {
        Ok((cell, _)) => {
            let _ = cellc::report::summary::cell_summary(&cell);
            Ok(Front::Cell(Box::new(cell)))
        }
        Err(f) => {
            let diags = f.diagnostics();
            let _ = cellc::render_diagnostics(&f.sources, &diags);
            if diags.iter().any(|d| d.primary.is_some()) {
                Ok(Front::Rejected)
            } else {
                Err(format!(
                    "rejected without a position: {:?}",
                    diags.iter().map(|d| &d.message).collect::<Vec<_>>()
                ))
            }
        }
    }
}

/// The grid of [`pipeline`]: small, so that a case takes milliseconds.
pub const SMALL_GRID: DpGrid = DpGrid {
    n_tau: 12,
    n_nu: 12,
    n_t: 40,
    stretch: 3.0,
    refine: 0,
    nu_grading: 1.0,
};

/// Cells larger than this skip [`pipeline`] (its time stays bounded).
pub const MAX_PIPELINE_OPS: usize = 24;

/// A bounded `energy` and `solve` of `cell`: the DP on [`SMALL_GRID`], the minimum cycle and
/// the energy schedule with a 2 s budget. Errors are values; every number of a schedule
/// found must be finite. `Err` names a number that is not.
pub fn pipeline(cell: &Cell) -> Result<(), String> {
    if cell.operations.len() > MAX_PIPELINE_OPS {
        return Ok(());
    }
    let mut grid = SMALL_GRID;
    grid.nu_grading = cell.settings.dp.nu_grading;
    let Ok(curves) = cellc::cell_energy_with(cell, grid, &|| {}) else {
        return Ok(());
    };
    for (i, c) in curves.iter().enumerate() {
        let Some(c) = c else { continue };
        if !(c.t0.is_finite() && c.t0 > 0.0) {
            return Err(format!("operation {i}: T0 = {}", c.t0));
        }
        if c.dynamic.iter().any(|e| e.is_nan()) {
            return Err(format!("operation {i}: a NaN energy"));
        }
    }
    let Ok(inputs) = Inputs::from_cell(cell, &curves, Scaling::Dynamic) else {
        return Ok(());
    };
    let opts: ScheduleOptions = cellc::SolveOptions {
        time_limit: Some(2.0),
        ..Default::default()
    }
    .into();
    let Ok(mc) = cellc::min_cycle(cell, &inputs, &opts) else {
        return Ok(());
    };
    if !(mc.seconds.is_finite() && mc.seconds >= 0.0) {
        return Err(format!("minimum cycle {}", mc.seconds));
    }
    let bound = match cell.settings.cycle {
        None => mc.seconds,
        Some(cellc::CycleBound::Absolute { seconds, .. }) => seconds,
        Some(cellc::CycleBound::RelativeToMinimum { ratio, .. }) => ratio * mc.seconds,
    };
    let Ok(s) = cellc::solve_at(cell, &inputs, bound, &mc, &opts) else {
        return Ok(());
    };
    let motions = cell
        .operations
        .iter()
        .filter(|o| matches!(o.kind, OperationKind::Move(_)))
        .count();
    let doc = cellc::report::json::results(cell, &s, Scaling::Dynamic, None);
    let text = cellc::report::json::to_text(&doc);
    if text.contains("NaN") || text.contains("inf") {
        return Err(format!(
            "results.json with a non-finite number ({motions} motions)"
        ));
    }
    Ok(())
}

/// Byte offsets and lengths of the numbers in `text` (digits with an optional fraction and
/// exponent), outside comments and strings.
fn numbers(text: &str) -> Vec<(usize, usize)> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let (mut i, mut in_str) = (0, false);
    while i < b.len() {
        let c = b[i];
        if in_str {
            in_str = c != b'"';
            i += 1;
        } else if c == b'"' {
            in_str = true;
            i += 1;
        } else if c == b'/' && b.get(i + 1) == Some(&b'/') {
            while i < b.len() && b[i] != b'\n' {
                i += 1;
            }
        } else if c.is_ascii_digit()
            && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_'))
        {
            let start = i;
            while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
                i += 1;
            }
            if i < b.len()
                && (b[i] == b'e' || b[i] == b'E')
                && b.get(i + 1)
                    .is_some_and(|d| d.is_ascii_digit() || *d == b'-')
            {
                i += 2;
                while i < b.len() && b[i].is_ascii_digit() {
                    i += 1;
                }
            }
            out.push((start, i - start));
        } else {
            i += 1;
        }
    }
    out
}

/// The values every chosen number is replaced with.
pub const VALUES: [&str; 6] = ["0", "-1", "-0.5", "1e308", "1e-300", "NaN"];

/// Mutants of `text`, deterministic, at most about `budget` of them: every number (a
/// stride of them when there are many) replaced by each of [`VALUES`]; whitespace-separated
/// tokens deleted and duplicated; the text truncated at evenly spread char boundaries.
/// Each is `(what was done, the text)`.
pub fn mutants(text: &str, budget: usize) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let nums = numbers(text);
    let per = (budget / 3).max(VALUES.len());
    let stride = (nums.len() * VALUES.len()).div_ceil(per).max(1);
    for (k, &(at, len)) in nums.iter().enumerate().step_by(stride) {
        let v = VALUES[k % VALUES.len()];
        let mut t = String::with_capacity(text.len() + 8);
        t.push_str(&text[..at]);
        t.push_str(v);
        t.push_str(&text[at + len..]);
        out.push((format!("number {} at {at} -> {v}", &text[at..at + len]), t));
    }
    let tokens: Vec<(usize, usize)> = {
        let mut v = Vec::new();
        let mut start = None;
        for (i, c) in text.char_indices().chain([(text.len(), ' ')]) {
            match (c.is_whitespace(), start) {
                (false, None) => start = Some(i),
                (true, Some(s)) => {
                    v.push((s, i));
                    start = None;
                }
                _ => {}
            }
        }
        v
    };
    let stride = tokens.len().div_ceil(per / 2 + 1).max(1);
    for &(s, e) in tokens.iter().step_by(stride) {
        out.push((
            format!("token {:?} deleted", &text[s..e]),
            format!("{}{}", &text[..s], &text[e..]),
        ));
        out.push((
            format!("token {:?} duplicated", &text[s..e]),
            format!("{} {}", &text[..e], &text[s..]),
        ));
    }
    let cuts = per.min(text.len());
    for k in 1..=cuts {
        let mut at = text.len() * k / (cuts + 1);
        while !text.is_char_boundary(at) {
            at -= 1;
        }
        out.push((format!("truncated at {at}"), text[..at].to_string()));
    }
    out
}

/// What the front end made of a cyclic `.cell` text, or `Err` when a rejection has no
/// positioned diagnostic. An ordinary cell is `Ok(None)`.
pub fn cyclic_front(
    name: &str,
    text: &str,
) -> Result<Option<cellc::model::cyclic::CyclicCell>, String> {
    let _ = cellc::format_cell(text, cellc::FileId(0));
    match cellc::load_any_str(name, text) {
        Ok(cellc::AnyCell::Cyclic(cell, _)) => Ok(Some(cell)),
        Ok(cellc::AnyCell::Ordinary(..)) => Ok(None),
        Err(f) => positioned(&f.sources, &f.diagnostics()).map(|()| None),
    }
}

/// `Ok` when at least one of `diags` points into the sources (rendering them on the way).
fn positioned(sources: &cellc::SourceMap, diags: &[cellc::Diagnostic]) -> Result<(), String> {
    let _ = cellc::render_diagnostics(sources, diags);
    if diags.iter().any(|d| d.primary.is_some()) {
        Ok(())
    } else {
        Err(format!(
            "rejected without a position: {:?}",
            diags.iter().map(|d| &d.message).collect::<Vec<_>>()
        ))
    }
}

/// A dataset's text: parsed, and every instance (at most `max`) written as a cyclic `.cell`
/// that must read back as the instance (`import`'s promise). The instances, or `Err` naming
/// a rejection without a position or a round trip that differs.
pub fn dataset_front(
    name: &str,
    text: &str,
    max: usize,
) -> Result<Vec<cellc::model::cyclic::CyclicCell>, String> {
    let data = match cellc::parse_dataset(name, text.to_string()) {
        Ok(d) => d,
        Err(e) => return positioned(&e.sources, &e.diagnostics).map(|()| Vec::new()),
    };
    for (k, cell) in data.instances.iter().take(max).enumerate() {
        let origin = cellc::Origin {
            file: name.to_string(),
            index: k,
            ..cellc::Origin::default()
        };
        let Ok(cell_text) = cellc::to_cell(cell, &origin) else {
            continue;
        };
        match cyclic_front("imported.cell", &cell_text)? {
            Some(back) => {
                let diff = cellc::differences(&cellc::as_written(cell), &back);
                if !diff.is_empty() {
                    return Err(format!("instance {k} reads back differently: {diff:?}"));
                }
            }
            None => return Err(format!("instance {k} did not read back as a cyclic cell")),
        }
    }
    Ok(data.instances)
}

/// Cyclic cells larger than this skip [`cyclic_pipeline`].
pub const MAX_CYCLIC_ACTIVITIES: usize = 120;

/// A bounded solve of a cyclic cell (2 s): errors are values; a schedule's energy, objective
/// and bound must be finite, the energy not negative, and the checker must accept it.
pub fn cyclic_pipeline(cell: &cellc::model::cyclic::CyclicCell) -> Result<(), String> {
    use cellc::{CyclicOptions, solve_cyclic as solve};
    let acts: usize = cell
        .robots
        .iter()
        .map(|r| r.statics.len() + r.dynamics.len())
        .sum();
    if acts > MAX_CYCLIC_ACTIVITIES {
        return Ok(());
    }
    let mut opts = CyclicOptions::default();
    opts.solver.time_limit = Some(2.0);
    opts.solver.threads = Some(1);
    let Ok(r) = solve(cell, &opts) else {
        return Ok(());
    };
    let Some(check) = &r.check else {
        return Ok(());
    };
    if !(check.energy.is_finite() && check.energy >= -1e-6) {
        return Err(format!("a schedule of energy {}", check.energy));
    }
    if !(r.objective.is_finite() && r.bound <= r.objective + 1e-6 * r.objective.abs().max(1.0)) {
        return Err(format!("objective {} with bound {}", r.objective, r.bound));
    }
    if !check.ok() {
        return Err(format!(
            "the checker rejects the schedule: {:?}",
            check.violations
        ));
    }
    Ok(())
}

/// Mutants of an XML text, as [`mutants`] but with the numbers inside attribute values too
/// (where a dataset keeps its ids, degrees and coefficients), and elements deleted.
pub fn xml_mutants(text: &str, budget: usize) -> Vec<(String, String)> {
    let mut out = Vec::new();
    let b = text.as_bytes();
    let mut nums = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let starts = (b[i].is_ascii_digit() || b[i] == b'-')
            && (i == 0 || !(b[i - 1].is_ascii_alphanumeric() || b[i - 1] == b'_'));
        if starts {
            let s = i;
            i += 1;
            while i < b.len() && (b[i].is_ascii_digit() || b"eE.+-".contains(&b[i])) {
                i += 1;
            }
            if text[s..i].parse::<f64>().is_ok() {
                nums.push((s, i - s));
            }
        } else {
            i += 1;
        }
    }
    let per = (budget / 2).max(VALUES.len());
    let values = ["0", "-1", "1e15", "1e-300", "NaN", "100", "4294967296"];
    let stride = (nums.len() * values.len()).div_ceil(per).max(1);
    for (k, &(at, len)) in nums.iter().enumerate().step_by(stride) {
        let v = values[k % values.len()];
        let t = format!("{}{v}{}", &text[..at], &text[at + len..]);
        out.push((format!("number {} at {at} -> {v}", &text[at..at + len]), t));
    }
    let opens: Vec<usize> = text.match_indices('<').map(|(i, _)| i).collect();
    let stride = opens.len().div_ceil(per / 2 + 1).max(1);
    for &s in opens.iter().step_by(stride) {
        let Some(len) = text[s..].find('>') else {
            continue;
        };
        let e = s + len + 1;
        out.push((
            format!("tag {:?} deleted", &text[s..e]),
            format!("{}{}", &text[..s], &text[e..]),
        ));
    }
    out
}
