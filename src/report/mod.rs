//! Reports: files written whole or not at all, tables, JSON and SVG plots.

pub mod plot;
pub mod profiles;

use std::io::Write;
use std::path::Path;

/// Writes `bytes` to `path` atomically: to a temporary file beside it, then renamed over it, so
/// that a reader never sees a half-written file and a failed run leaves no partial output.
/// A symbolic link is followed (the file it names is replaced, the link kept). What is not a
/// regular file (`/dev/stdout`, `/dev/full`, a FIFO) is written in place: renamed over, it was
/// replaced by a regular file (as root, `/dev/full` itself) and the write reported done.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let resolved = match std::fs::symlink_metadata(path) {
        Ok(m) if m.file_type().is_symlink() => std::fs::canonicalize(path).ok(),
        _ => None,
    };
    let path = resolved.as_deref().unwrap_or(path);
    if std::fs::metadata(path).is_ok_and(|m| !m.is_file()) {
        let mut f = std::fs::OpenOptions::new().write(true).open(path)?;
        return f.write_all(bytes).and_then(|()| f.flush());
    }
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "out".into());
    let tmp = dir.join(format!(".{name}.tmp{}", std::process::id()));
    let result = (|| {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// HiGHS meets bounds within its primal feasibility tolerance (1e-7): a time that far below
/// zero is solver noise.
pub const SOLVER_NOISE: f64 = 1e-6;

/// A time from the solver as reported: noise below zero (`-1e-9`, `-0`) is 0.
pub fn solver_time(t: f64) -> f64 {
    if t <= 0.0 && t > -SOLVER_NOISE {
        0.0
    } else {
        t
    }
}

/// Text for terminals and drawings: control characters (which a terminal obeys and XML
/// forbids) become U+FFFD.
pub fn printable(s: &str) -> String {
    s.chars()
        .map(|c| if c.is_control() { '\u{fffd}' } else { c })
        .collect()
}

/// The widest a name column of a table grows: longer names overflow their column instead of
/// widening every row (a name of 65 536 characters would otherwise make each row that wide,
/// and `format!` refuses widths above `u16::MAX`).
pub const NAME_COLUMN_MAX: usize = 48;

/// The width of a name column: the longest of `names` (in characters), at least `min`, at
/// most [`NAME_COLUMN_MAX`].
pub fn name_column<'a>(names: impl IntoIterator<Item = &'a str>, min: usize) -> usize {
    let longest = names.into_iter().map(|n| n.chars().count()).max();
    longest.unwrap_or(0).clamp(min, NAME_COLUMN_MAX.max(min))
}

/// "minimum cycle time 12.800 s" when proven; otherwise what is known: "minimum cycle time at
/// most 16.400 s (at least 15.100 s proven; node_limit)".
pub fn minimum_text(mc: &crate::schedule::MinCycle) -> String {
    if mc.status == crate::milp::SolveStatus::Optimal {
        return format!("minimum cycle time {:.3} s", mc.seconds);
    }
    let proven = if mc.bound.is_finite() && mc.bound > 0.0 {
        format!("at least {:.3} s proven", mc.bound)
    } else {
        "no lower bound proven".to_string()
    };
    format!(
        "minimum cycle time at most {:.3} s ({proven}; {})",
        mc.seconds,
        mc.status.as_str()
    )
}

/// `1 zone`, `2 zones`.
pub fn plural(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

pub mod benchmark;
pub mod certify;
pub mod energy;
pub mod energy_table;
pub mod gantt;
pub mod json;
pub mod orders;
pub mod study;
pub mod summary;
pub mod sweep;
pub mod table;
