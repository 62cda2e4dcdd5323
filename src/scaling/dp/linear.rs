//! Linear time scaling: `E_lin(ν)` from a table of the DP quadrature's nodes, the baseline of
//! both methods.
//!
//! At constant ν (u = 0) time is τ/ν, so the Gauss–Legendre nodes of every piece
//! ([`DpModel::integrate`]) sit at the same τ for every ν: their coefficients are interpolated
//! once, into a polynomial of the power in ν per node, and `E_lin(ν) = (1/ν) Σ_n W_n P_n(ν)`
//! (clipped per node under `bus`, per joint and node under `none`), with `W_n` the node's
//! weight times its piece's length in τ. The same nodes, coefficients and clipping as the
//! transition costs at ν_k = ν_k+1, so the same values up to rounding, at a fraction of the
//! work (no times to solve for, no cells to look up) — the 5 800 durations of an energy
//! function cost as much as a few hundred before.

use super::{CostTables, DpError, NuProfile, Regeneration, admits_rows};
use crate::scaling::projected::{JointBounds, JointDrive, JointRow, PathSamples};
use crate::scaling::quad::{GL2, GL3, GL4};

/// Linear scaling of one path: the quadrature nodes at constant ν and the rows at the step
/// boundaries for the limit checks. Built from the same path samples as the DP
/// ([`Linear::new`]), and owned by a [`super::DpModel`] or, for the exact method, by itself.
#[derive(Debug, Clone)]
pub struct Linear {
    /// Regeneration model.
    pub regen: Regeneration,
    /// T0, s.
    pub t0: f64,
    /// The DP's τ steps.
    n_tau: usize,
    dof: usize,
    drives: Vec<JointDrive>,
    bounds: Vec<JointBounds>,
    /// Rows at the step boundaries (nodes 0..=N_τ).
    node_rows: Vec<JointRow>,
    /// Per node: weight (s of τ), then the power's coefficients of ν⁰..ν⁴ (`full`, `bus`).
    total: Vec<[f64; 6]>,
    /// Per node and joint: b, c, d, dq of eq. (5) at u = 0 (`none`), the node's weight in
    /// `weight`.
    joint: Vec<[f64; 4]>,
    weight: Vec<f64>,
}

impl Linear {
    /// Linear scaling of the path of `samples` (laid out for the DP's τ steps) under `regen`.
    pub fn new(samples: &PathSamples, regen: Regeneration) -> Result<Linear, DpError> {
        if !samples.is_consistent() {
            return Err(DpError::InconsistentSamples);
        }
        let delta = samples.t0 / samples.steps.max(1) as f64;
        let tables = CostTables::new(samples, &samples.drives, delta);
        let mut node_rows = Vec::with_capacity((samples.steps + 1) * samples.dof);
        for k in 0..=samples.steps {
            node_rows.extend_from_slice(samples.sample(samples.node_sample(k)));
        }
        Ok(Self::from_tables(
            &tables,
            samples,
            node_rows,
            samples.effective_bounds(),
            regen,
        ))
    }

    /// The table from the DP's cost tables of `samples`, with the rows at the step boundaries
    /// and the (widened) limits the DP uses.
    pub(super) fn from_tables(
        tables: &CostTables,
        samples: &PathSamples,
        node_rows: Vec<JointRow>,
        bounds: Vec<JointBounds>,
        regen: Regeneration,
    ) -> Linear {
        let n_tau = samples.steps;
        let delta = samples.t0 / n_tau.max(1) as f64;
        let mut t = Linear {
            regen,
            t0: samples.t0,
            n_tau,
            dof: samples.dof,
            drives: samples.drives.clone(),
            bounds,
            node_rows,
            total: Vec::new(),
            joint: Vec::new(),
            weight: Vec::new(),
        };
        for k in 0..n_tau {
            let (a, b) = (
                tables.step_spans[k] as usize,
                tables.step_spans[k + 1] as usize,
            );
            for sp in &tables.spans[a..b] {
                let rule: (&[f64], &[f64]) = match sp.nq {
                    2 => (&GL2.0, &GL2.1),
                    3 => (&GL3.0, &GL3.1),
                    _ => (&GL4.0, &GL4.1),
                };
                for (&x, &wq) in rule.0.iter().zip(rule.1) {
                    // φ of the node: its time fraction is its τ fraction at constant ν.
                    let phi = sp.lo + x * (sp.hi - sp.lo);
                    let p = ((phi - sp.lo) * sp.scale).clamp(0.0, sp.cells as f64);
                    let c = (p as u32).min(sp.cells - 1);
                    let (cell, w) = ((sp.cell + c) as usize, p - c as f64);
                    let weight = wq * (sp.hi - sp.lo) * delta;
                    t.push_node(tables, cell, w, weight);
                }
            }
        }
        t
    }

    fn push_node(&mut self, tables: &CostTables, cell: usize, w: f64, weight: f64) {
        match self.regen {
            Regeneration::Full | Regeneration::Bus => {
                let c = &tables.poly[cell];
                let co = |i: usize| c[i] + w * c[9 + i];
                self.total.push([weight, co(8), co(7), co(6), co(5), co(4)]);
            }
            Regeneration::None => {
                self.weight.push(weight);
                for c in &tables.joint[cell * self.dof..(cell + 1) * self.dof] {
                    let at = |i: usize| c[i] + w * c[5 + i];
                    self.joint.push([at(1), at(2), at(3), at(4)]);
                }
            }
        }
    }

    /// `ν · E_lin(ν)` from the table: `Σ_n W_n P_n(ν)` under the model's regeneration.
    fn sum(&self, nu: f64) -> f64 {
        let poly = |c: &[f64; 6]| c[1] + nu * (c[2] + nu * (c[3] + nu * (c[4] + nu * c[5])));
        match self.regen {
            Regeneration::Full => self.total.iter().map(|c| c[0] * poly(c)).sum(),
            Regeneration::Bus => self.total.iter().map(|c| c[0] * poly(c).max(0.0)).sum(),
            Regeneration::None => self
                .weight
                .iter()
                .zip(self.joint.chunks_exact(self.dof))
                .map(|(&wn, rows)| {
                    let p: f64 = rows
                        .iter()
                        .zip(&self.drives)
                        .map(|(r, dr)| {
                            let tq = (r[0] * nu + r[1]) * nu + r[2]; // eq. (5), u = 0
                            (dr.copper * tq * tq + dr.emf * tq * r[3] * nu).max(0.0) // eq. (7)
                        })
                        .sum();
                    wn * p
                })
                .sum(),
        }
    }

    /// Energy of the whole path at constant ν (linear time scaling to duration T0/ν), J;
    /// `INFINITY` if a limit is broken.
    pub fn energy(&self, nu: f64) -> f64 {
        self.energies(&[nu])[0]
    }

    /// [`energy`](Self::energy) at every ν of `nus`; `INFINITY` where u = 0 breaks a limit at
    /// a step boundary.
    pub fn energies(&self, nus: &[f64]) -> Vec<f64> {
        nus.iter()
            .map(|&nu| {
                let ok = nu > 0.0
                    && self
                        .node_rows
                        .chunks_exact(self.dof)
                        .take(self.n_tau + 1)
                        .all(|rows| admits_rows(rows, &self.bounds, nu, 0.0));
                if ok { self.sum(nu) / nu } else { f64::INFINITY }
            })
            .collect()
    }

    /// The ν profile of linear scaling to `duration` (constant ν = T0/t_f, u = 0) on the DP's
    /// step boundaries.
    pub fn profile(&self, duration: f64) -> NuProfile {
        let n_tau = self.n_tau;
        let delta = self.t0 / n_tau.max(1) as f64;
        let nu = (self.t0 / duration).clamp(0.0, 1.0);
        let h = if nu > 0.0 { delta / nu } else { f64::INFINITY };
        let e = self.energy(nu);
        NuProfile {
            tau: (0..=n_tau).map(|k| k as f64 * delta).collect(),
            nu: vec![nu; n_tau + 1],
            t: (0..=n_tau).map(|k| k as f64 * h).collect(),
            u: vec![0.0; n_tau],
            duration: n_tau as f64 * h,
            wait: 0.0,
            dp_energy: e,
            path_energy: e,
        }
    }
}
