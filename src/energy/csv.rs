//! A sampled motion evaluated from CSV (`cellc dynamics`): per row the joint torques (RNEA),
//! joint powers (eq. 7) and the total under a regeneration model, and the energy under every
//! model by the trapezoidal rule (eq. 8). Rows are read by the shared numeric CSV reader.

use std::fmt::Write as _;

use super::{EnergyByRegen, MotionPower, pick};
use crate::dynamics::{Data, RobotModel};
use crate::model::Regeneration;
use crate::numcsv::NumCsvError;

/// Why a motion CSV was rejected; `line` is 1-based.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CsvError {
    /// A row with the wrong number of columns.
    #[error(
        "line {line}: {found} columns, expected {expected} \
         (t, then {dof} positions, {dof} velocities, {dof} accelerations)"
    )]
    Columns {
        /// Line number.
        line: usize,
        /// `1 + 3 n`.
        expected: usize,
        /// Columns found.
        found: usize,
        /// The robot's dof.
        dof: usize,
    },
    /// A cell that is not a finite number.
    #[error("line {line}, column {column}: `{text}` is not a number")]
    Number {
        /// Line number.
        line: usize,
        /// Column, 1-based.
        column: usize,
        /// The text of the cell.
        text: String,
    },
    /// A time not after the previous row's.
    #[error("line {line}: time is not after the previous row's (times must increase)")]
    Time {
        /// Line number.
        line: usize,
    },
    /// No data rows.
    #[error("the motion file has no data rows")]
    Empty,
    /// A row whose torques or powers are not finite (values too large for the dynamics).
    #[error("line {line}: the torques or powers of this sample are not finite (values too large)")]
    NotFinite {
        /// Line number.
        line: usize,
    },
    /// Text the CSV reader cannot split into fields.
    #[error("line {line}: {message}")]
    Syntax {
        /// Line number.
        line: usize,
        /// The reader's message.
        message: String,
    },
}

impl CsvError {
    /// The error of the shared numeric CSV reader, for a robot of `dof` joints.
    fn from_numcsv(e: NumCsvError, dof: usize) -> CsvError {
        match e {
            NumCsvError::Width {
                line,
                expected,
                found,
                ..
            } => CsvError::Columns {
                line,
                expected,
                found,
                dof,
            },
            NumCsvError::Number {
                line, column, text, ..
            } => CsvError::Number { line, column, text },
            NumCsvError::Syntax { line, message } => CsvError::Syntax { line, message },
        }
    }
}

/// The result of evaluating a motion.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluation {
    /// Output CSV text: header, then one row per sample.
    pub csv: String,
    /// Energy by regeneration model, J.
    pub energy: EnergyByRegen,
    /// Number of samples.
    pub samples: usize,
    /// First and last time, s.
    pub span: (f64, f64),
}

/// Evaluates the motion CSV `text` on `model`: per row torques (RNEA), joint powers (eq. 7) and
/// the total under `regen`; the energy under every model by the trapezoidal rule (eq. 8).
pub fn evaluate_csv(
    model: &RobotModel,
    text: &str,
    regen: Regeneration,
) -> Result<Evaluation, CsvError> {
    let n = model.dof();
    let width = 1 + 3 * n;
    let mut data = Data::new(model);
    let mut motion = MotionPower::new(n);
    let mut csv = String::from("t");
    for prefix in ["tau", "p"] {
        for i in 1..=n {
            let _ = write!(csv, ",{prefix}{i}");
        }
    }
    csv.push_str(",p_total\n");
    let rows = crate::numcsv::rows(text, width).map_err(|e| CsvError::from_numcsv(e, n))?;
    let mut samples = 0;
    let mut first = 0.0;
    let mut last = f64::NEG_INFINITY;
    for row in rows {
        let t = row.values[0];
        if t <= last {
            return Err(CsvError::Time { line: row.line });
        }
        last = t;
        if samples == 0 {
            first = t;
        }
        let (q, rest) = row.values[1..].split_at(n);
        let (qd, qdd) = rest.split_at(n);
        let total = pick(motion.push(model, &mut data, t, q, qd, qdd), regen);
        let finite = |v: &f64| v.is_finite();
        if !(total.is_finite()
            && motion.torques().iter().all(finite)
            && motion.powers().iter().all(finite))
        {
            return Err(CsvError::NotFinite { line: row.line });
        }
        let _ = write!(csv, "{t:?}");
        for v in motion.torques().iter().chain(motion.powers()) {
            let _ = write!(csv, ",{v:?}");
        }
        let _ = writeln!(csv, ",{total:?}");
        samples += 1;
    }
    if samples == 0 {
        return Err(CsvError::Empty);
    }
    Ok(Evaluation {
        csv,
        energy: motion.energy(),
        samples,
        span: (first, last),
    })
}
