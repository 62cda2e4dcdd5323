//! The JSON document of `cellc energy --json` ([`EnergyDoc`], schema `cellc-energy/1`,
//! described in `docs/results-schema.md`).
//!
//! In: the energy curves of some motion operations ([`crate::scaling::EnergyCurves`]) and the DP
//! grid they were computed on. Out: the document as serde types, with the conventions of
//! [`super::json`]: fields declared in sorted order, every float a [`Num`].

use serde::{Deserialize, Serialize};

use super::json::Num;
use crate::model::{DpGrid, EnergyMethod};
use crate::scaling::EnergyCurves;

/// Schema identifier of the energy document, written as `"schema"`.
pub const ENERGY_SCHEMA: &str = "cellc-energy/1";

/// `cellc energy --json`: the energy functions of the chosen operations.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EnergyDoc {
    /// The DP grid of the whole-range run.
    pub grid: Grid,
    /// How the dynamic energy functions were computed (`dp`, `exact`).
    pub method: EnergyMethod,
    /// One entry per operation, in declaration order.
    pub operations: Vec<OperationCurves>,
    /// [`ENERGY_SCHEMA`].
    pub schema: String,
}

/// The DP grid (`model::DpGrid` without the ν grading).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Grid {
    /// Grid points along ν.
    pub n_nu: usize,
    /// Grid points along t.
    pub n_t: usize,
    /// Steps along τ.
    pub n_tau: usize,
    /// Refinement runs near T0.
    pub refine: usize,
    /// Longest execution time as a multiple of T0.
    pub stretch: Num,
}

/// One operation's energy functions on its t_f grid (all four lists of the same length).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OperationCurves {
    /// Execution times t_f, s, increasing from T0 to `stretch · T0`.
    #[serde(rename = "durations_s")]
    pub durations: Vec<Num>,
    /// Dynamic time scaling E*(t_f), J (`null` where infeasible on the grid).
    #[serde(rename = "dynamic_J")]
    pub dynamic: Vec<Num>,
    /// Holding power at the end pose, W.
    #[serde(rename = "hold_power_end_W")]
    pub hold_power_end: Num,
    /// Holding power at the start pose, W.
    #[serde(rename = "hold_power_start_W")]
    pub hold_power_start: Num,
    /// Linear scaling, J.
    #[serde(rename = "linear_J")]
    pub linear: Vec<Num>,
    /// No scaling: E(T0) plus holding at the end pose, J.
    #[serde(rename = "none_J")]
    pub none: Vec<Num>,
    /// The operation's qualified name, `robot.op`.
    pub op: String,
    /// Time-optimal duration T0, s.
    #[serde(rename = "t0_s")]
    pub t0: Num,
}

impl EnergyDoc {
    /// The document of named operations' curves on `grid`.
    pub fn new(
        curves: &[(String, EnergyCurves)],
        grid: &DpGrid,
        method: EnergyMethod,
    ) -> EnergyDoc {
        EnergyDoc {
            method,
            grid: Grid {
                n_nu: grid.n_nu,
                n_t: grid.n_t,
                n_tau: grid.n_tau,
                refine: grid.refine,
                stretch: Num(grid.stretch),
            },
            operations: curves
                .iter()
                .map(|(name, c)| OperationCurves::new(name, c))
                .collect(),
            schema: ENERGY_SCHEMA.to_string(),
        }
    }

    /// The document as pretty-printed JSON with a final newline.
    pub fn to_json(&self) -> Result<String, serde_json::Error> {
        let mut s = serde_json::to_string_pretty(self)?;
        s.push('\n');
        Ok(s)
    }
}

impl OperationCurves {
    /// One operation's entry.
    pub fn new(name: &str, c: &EnergyCurves) -> OperationCurves {
        let nums = |v: &[f64]| v.iter().copied().map(Num).collect();
        OperationCurves {
            durations: nums(&c.durations),
            dynamic: nums(&c.dynamic),
            hold_power_end: Num(c.hold_power_end),
            hold_power_start: Num(c.hold_power_start),
            linear: nums(&c.linear),
            none: nums(&c.none),
            op: name.to_string(),
            t0: Num(c.t0),
        }
    }
}
