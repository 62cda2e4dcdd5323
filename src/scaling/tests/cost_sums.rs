//! The DP's stage costs against independent integrations of the same trajectories.
//!
//! The reference q0(τ) is only piecewise smooth: TOPP-RA's s̈ is constant between its grid
//! points, so q0'' and the torque coefficient b jump there; the spline's knots and the joints'
//! reversals (Coulomb friction flips sign) are further breakpoints, and so are the samples of an
//! imported CSV motion. The stage costs split every τ step at them. Checked here:
//!
//! - a step cost across a breakpoint equals a brute-force integration of the same integrand;
//! - E_lin(t_f) equals the energy of the uniformly slowed reference q0(t·T0/t_f), recomputed
//!   through RNEA and the motor model (`trace::trace` with `Strategy::Linear`), on Puma 560
//!   waypoint paths at N_τ = 30, 40, 60 and with 200 and 201 TOPP-RA grid points, and on a CSV
//!   motion;
//! - E_dyn(t_f) equals the recomputed energy of the trajectory it traces (`Strategy::Dynamic`)
//!   for every regeneration model, on the default grid and the paper's 30/50/186.
//!
//! The recomputation integrates the sampled power by the trapezoidal rule. Across a jump of the
//! power that rule errs by up to half a sample period times the jump, so at 0.25 ms it is itself
//! off by up to 0.05 % near T0 (measured on `pumas-with-process-steps r1.a3` and `one-robot puma.reach`: 0.25 ms
//! against 0.01 ms, −0.05 % to +0.04 %; 0.05 ms against 0.01 ms within 0.012 %). The E_lin checks
//! (0.05 %) therefore compare with the recomputation at 0.05 ms; the E_dyn checks (0.2 %) with the
//! one at 0.25 ms, the rate `cellc trajectory --rate 0.25ms` reports.

use crate::DpModel;
use crate::Strategy;
use crate::model::{Cell, DpGrid, Regeneration};
use crate::scaling::dp::{self};
use crate::scaling::projected::{
    JointBounds, JointDrive, JointRow, PathSamples, SampleError, SampleLayout,
};
use crate::scaling::trace;
use crate::{OperationScaling, interp_at};

fn load(file: &str) -> Cell {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
    crate::load_file(&path).expect("example loads").0
}

fn scaling(
    file: &str,
    op: &str,
    topp: usize,
    regen: Regeneration,
    grid: DpGrid,
) -> OperationScaling {
    let mut c = load(file);
    c.settings.topp_points = topp;
    c.settings.regeneration = regen;
    let id = c.find_op(op).expect("operation");
    OperationScaling::with_method(&c, id, grid, crate::model::EnergyMethod::Dp)
        .expect("scaling model")
}

fn single_run(n_tau: usize) -> DpGrid {
    DpGrid {
        n_tau,
        n_t: 101,
        refine: 0,
        ..DpGrid::default()
    }
}

// ---- One step across a breakpoint -----------------------------------------------------------

/// A pure inertia J driven bang-bang over D (acceleration ±A, switching at T0/2), with copper
/// losses only, on `n_tau` steps: T = J q̈ = J (q0' u + q0'' ν²), P = T².
const J: f64 = 0.5;
const A: f64 = 2.0;
const D: f64 = 1.0;

fn t0() -> f64 {
    2.0 * (D / A).sqrt()
}

/// `(dq0/dτ, d²q0/dτ²)` at τ, on the accelerating half (`first`) or the braking half.
fn q0_on(tau: f64, first: bool) -> (f64, f64) {
    if first {
        (A * tau, A)
    } else {
        (A * (t0() - tau), -A)
    }
}

fn q0(tau: f64) -> (f64, f64) {
    q0_on(tau, tau <= t0() / 2.0)
}

fn inertia(n_tau: usize, breakpoints: Vec<f64>) -> DpModel {
    let grid = DpGrid {
        n_tau,
        n_nu: 11,
        n_t: 50,
        refine: 0,
        ..DpGrid::default()
    };
    let layout = SampleLayout {
        steps: n_tau,
        sub: 64,
        breakpoints,
    };
    let samples = PathSamples::from_fn(
        t0(),
        &layout,
        vec![JointDrive::from_motor(1.0, 1.0, 0.0, 1.0)],
        vec![JointBounds::UNLIMITED],
        |tau, rows: &mut [JointRow]| -> Result<(), SampleError> {
            let (dq, ddq) = q0(tau);
            rows[0] = JointRow {
                a: J * dq,
                b: J * ddq,
                c: 0.0,
                d: 0.0,
                dq,
                ddq,
            };
            Ok(())
        },
    )
    .expect("samples");
    DpModel::new(&samples, grid, Regeneration::Full, dp::DEFAULT_FRAC_ROWS).expect("model")
}

/// ∫ P dt over step k from ν0 to ν1 (u constant) by composite Simpson on 20 000 intervals,
/// split at the switch (each side integrated with its own formula).
fn brute_force(k: usize, n_tau: usize, nu0: f64, nu1: f64) -> f64 {
    let delta = t0() / n_tau as f64;
    let h = 2.0 * delta / (nu0 + nu1);
    let u = (nu1 - nu0) / h;
    let power = |t: f64, first: bool| {
        let (dq, ddq) = q0_on(k as f64 * delta + nu0 * t + 0.5 * u * t * t, first);
        let nu = nu0 + u * t;
        let torque = J * (dq * u + ddq * nu * nu);
        torque * torque
    };
    let simpson = |a: f64, b: f64, first: bool| {
        let n = 20_000;
        let w = (b - a) / n as f64;
        let mut s = power(a, first) + power(b, first);
        for i in 1..n {
            s += if i % 2 == 1 { 4.0 } else { 2.0 } * power(a + i as f64 * w, first);
        }
        s * w / 3.0
    };
    // Time at which τ(t) reaches T0/2, if inside the step.
    let d = t0() / 2.0 - k as f64 * delta;
    let start_first = d > 0.0;
    if d > 0.0 && d < delta {
        let cut = 2.0 * d / (nu0 + (nu0 * nu0 + 2.0 * u * d).sqrt());
        simpson(0.0, cut, true) + simpson(cut, h, false)
    } else {
        simpson(0.0, h, start_first)
    }
}

#[test]
fn a_step_across_a_breakpoint_integrates_both_sides() {
    // 5 steps: the switch at T0/2 lies in the middle of step 2. The cost tables interpolate
    // the power polynomial's coefficients linearly between samples (here Δ/64 apart): exact
    // for b² = (J A)², second order for a² = (J A τ)², hence the 1e-4 (5e-5 measured; with
    // Δ/512 1e-7). Without the breakpoint the samples' interpolation smears the jump of q0''
    // over one sample interval and the quadrature nodes see a smooth integrand that is not
    // there: 20–28 % off for every pair with u ≠ 0.
    let split = inertia(5, vec![t0() / 2.0]);
    let blind = inertia(5, Vec::new());
    for (nu0, nu1) in [(1.0, 0.5), (0.3, 0.9), (0.0, 0.4), (0.8, 0.0), (0.6, 0.6)] {
        let exact = brute_force(2, 5, nu0, nu1);
        let e = split.step_energy(2, nu0, nu1).expect("no limits");
        assert!(
            (e / exact - 1.0).abs() < 1e-4,
            "({nu0}, {nu1}): split {e} vs brute force {exact}"
        );
        let b = blind.step_energy(2, nu0, nu1).expect("no limits");
        if nu0 != nu1 {
            assert!(
                (b / exact - 1.0).abs() > 0.1,
                "({nu0}, {nu1}): {b} vs {exact}"
            );
        }
        // A step without a breakpoint.
        let exact1 = brute_force(1, 5, nu0, nu1);
        let e1 = split.step_energy(1, nu0, nu1).expect("no limits");
        assert!((e1 / exact1 - 1.0).abs() < 1e-4, "{e1} vs {exact1}");
    }
}

#[test]
fn pieces_end_at_breakpoints_with_one_sided_samples() {
    let t0 = 2.0;
    let bps = vec![0.3, 0.5, 1.0 + 1e-14, 1.7, 1.7 + 1e-15, -1.0, 3.0, f64::NAN];
    let layout = SampleLayout {
        steps: 4,
        sub: 3,
        breakpoints: bps,
    };
    let s = PathSamples::from_fn(
        t0,
        &layout,
        vec![JointDrive::from_motor(1.0, 1.0, 0.0, 1.0)],
        vec![JointBounds::UNLIMITED],
        |tau, rows: &mut [JointRow]| -> Result<(), SampleError> {
            rows[0].d = tau;
            Ok(())
        },
    )
    .expect("samples");
    // Steps of 0.5: [0, 0.3, 0.5] | [0.5, 1.0] | [1.0, 1.5] | [1.5, 1.7, 2.0]; 1.0 + 1e-14 is the
    // step boundary 1.0, the repeat of 1.7 is dropped, the rest is outside (0, T0).
    let ends: Vec<(f64, f64)> = s.pieces.iter().map(|p| (p.lo, p.hi)).collect();
    assert_eq!(
        ends,
        vec![
            (0.0, 0.3),
            (0.3, 0.5),
            (0.5, 1.0),
            (1.0, 1.5),
            (1.5, 1.7),
            (1.7, 2.0)
        ]
    );
    assert_eq!(s.step_start, vec![0, 2, 3, 4, 6]);
    for p in &s.pieces {
        // Uniform cells no longer than Δ/sub.
        assert!((p.hi - p.lo) / p.cells as f64 <= 0.5 / 3.0 + 1e-12);
        let first = s.sample(p.first)[0].d;
        let last = s.sample(p.first + p.cells)[0].d;
        // Breakpoint ends are sampled just inside the piece; other ends exactly.
        for (end, at, inside) in [(p.lo, first, 1.0), (p.hi, last, -1.0)] {
            let is_break = [0.3, 0.5, 1.0, 1.7]
                .iter()
                .any(|&b| (b - end).abs() < 1e-12);
            if is_break {
                let off = (at - end) * inside;
                assert!(off > 0.0 && off <= 1e-9 * t0 * 1.000_001, "{end}: {at}");
            } else {
                assert_eq!(at, end);
            }
        }
    }
}

// ---- Linear scaling against the recomputed slowed reference -------------------------------

/// Largest |E_lin / recomputed − 1| over `factors`·T0 and the N_τ of `n_taus`, recomputed at
/// `period` (one recomputation per duration: the slowed reference does not depend on N_τ).
fn linear_error(
    file: &str,
    op: &str,
    topp: usize,
    regen: Regeneration,
    n_taus: &[usize],
    factors: &[f64],
    period: f64,
) -> (f64, String) {
    let models: Vec<OperationScaling> = n_taus
        .iter()
        .map(|&n| scaling(file, op, topp, regen, single_run(n)))
        .collect();
    let t0 = models[0].t0();
    let mut worst = (0.0f64, String::new());
    for &f in factors {
        let tf = f * t0;
        let rec = trace::trace(&models[0], tf, Strategy::Linear, period).expect("trace");
        for (s, &n) in models.iter().zip(n_taus) {
            let e = s.linear().energy(t0 / tf);
            let rel = e / rec.energy - 1.0;
            if rel.abs() >= worst.0.abs() {
                worst = (rel, format!("{op} topp {topp} N_tau {n} at {f} T0"));
            }
        }
    }
    worst
}

#[test]
fn linear_energy_is_the_energy_of_the_slowed_reference() {
    // Before the split the same comparison was off by up to 1.06 % (puma.reach, 201 TOPP-RA
    // points, N_τ = 30, at T0) and flipped sign between 200 and 201 points.
    let paths = [
        ("examples/one-robot.cell", "puma.carry"),
        ("examples/one-robot.cell", "puma.reach"),
        ("examples/pumas-with-process-steps.cell", "r1.a3"),
        ("examples/pumas-with-process-steps.cell", "r4.a3"),
    ];
    for (file, op) in paths {
        for topp in [200, 201] {
            let (rel, at) = linear_error(
                file,
                op,
                topp,
                Regeneration::Bus,
                &[30, 40, 60],
                &[1.0, 1.2, 2.0],
                5e-5,
            );
            assert!(rel.abs() < 5e-4, "{at}: {:+.4} %", 100.0 * rel);
        }
    }
}

#[test]
fn linear_energy_matches_under_every_regeneration_model() {
    for regen in [Regeneration::Full, Regeneration::None] {
        for topp in [200, 201] {
            let (rel, at) = linear_error(
                "examples/pumas-with-process-steps.cell",
                "r1.a3",
                topp,
                regen,
                &[30, 40, 60],
                &[1.0, 1.5],
                5e-5,
            );
            assert!(rel.abs() < 5e-4, "{regen:?} {at}: {:+.4} %", 100.0 * rel);
        }
    }
}

#[test]
fn linear_energy_matches_on_a_sampled_motion() {
    // examples/sampled-move.cell: a CSV exported every 12 ms, its samples the breakpoints.
    let (rel, at) = linear_error(
        "examples/sampled-move.cell",
        "puma.carry",
        200,
        Regeneration::Bus,
        &[30, 40, 60],
        &[1.0, 1.2, 2.0, 3.5],
        5e-5,
    );
    assert!(rel.abs() < 5e-4, "{at}: {:+.4} %", 100.0 * rel);
}

// ---- Dynamic scaling against its own recomputed trajectory --------------------------------

fn paper_grid() -> DpGrid {
    DpGrid {
        n_tau: 30,
        n_nu: 50,
        n_t: 186,
        ..DpGrid::default()
    }
}

/// Largest |recomputed / E_dyn − 1| of the traced trajectories at `factors`·T0, at 0.25 ms.
fn dynamic_error(op: &str, regen: Regeneration, grid: DpGrid, factors: &[f64]) -> (f64, f64) {
    dynamic_error_in("examples/one-robot.cell", op, regen, grid, factors).0
}

/// [`dynamic_error`] on any cell, with the most knots of a traced profile (more than N_τ + 1
/// when a step is a singular arc).
fn dynamic_error_in(
    file: &str,
    op: &str,
    regen: Regeneration,
    grid: DpGrid,
    factors: &[f64],
) -> ((f64, f64), usize) {
    let s = scaling(file, op, 200, regen, grid);
    let c = s.curves().expect("curves");
    let (mut worst, mut knots) = ((0.0f64, 0.0), 0);
    for &f in factors {
        let tf = f * s.t0();
        let e = interp_at(&c.durations, &c.dynamic, tf);
        let tr = trace::trace(&s, tf, Strategy::Dynamic, 2.5e-4).expect("trace");
        assert!(
            (tr.duration / tf - 1.0).abs() < 1e-9,
            "{} vs {tf}",
            tr.duration
        );
        let rel = tr.energy / e - 1.0;
        if rel.abs() >= worst.0.abs() {
            worst = (rel, f);
        }
        knots = knots.max(tr.profile.map_or(0, |p| p.tau.len()));
    }
    (worst, knots)
}

#[test]
fn dynamic_energy_is_the_energy_of_its_trajectory() {
    let factors = [1.01, 1.1, 1.5, 2.5, 4.5];
    for regen in [Regeneration::Full, Regeneration::Bus, Regeneration::None] {
        for (name, grid) in [("default", DpGrid::default()), ("30/50/186", paper_grid())] {
            let (rel, f) = dynamic_error("puma.carry", regen, grid, &factors);
            assert!(
                rel.abs() < 2e-3,
                "{regen:?} {name} at {f} T0: {:+.3} %",
                100.0 * rel
            );
        }
    }
}

#[test]
fn dynamic_energy_matches_on_a_second_path() {
    let factors = [1.01, 1.2, 2.0, 4.5];
    for (name, grid) in [("default", DpGrid::default()), ("30/50/186", paper_grid())] {
        let (rel, f) = dynamic_error("puma.reach", Regeneration::Bus, grid, &factors);
        assert!(rel.abs() < 2e-3, "{name} at {f} T0: {:+.3} %", 100.0 * rel);
    }
}

/// Where the optimum brakes on a singular arc (`bus`, `none`: power held at zero), the traced
/// trajectories take arc steps — their profiles have sub-knots — and still recompute, through
/// RNEA at 0.25 ms, to the energy function's value: within 0.3 %, and where they differ by more
/// than 0.2 % (ur.back under `none` at 1.02·T0: −0.25 %) the trajectory is the cheaper one —
/// the traceback also takes arcs into the virtual rows, whose values the forward pass only
/// interpolates between grid rows.
#[test]
fn arc_steps_are_the_energy_of_their_trajectory() {
    let factors = [1.02, 1.1, 1.3, 1.6];
    let grid = DpGrid::default();
    for (op, regen) in [
        ("ur.swing", Regeneration::Bus),
        ("ur.back", Regeneration::Bus),
        ("ur.back", Regeneration::None),
        ("puma.lift", Regeneration::Bus),
    ] {
        let file = "tests/cells/exact-paths.cell";
        let ((rel, f), knots) = dynamic_error_in(file, op, regen, grid, &factors);
        assert!(
            knots > grid.n_tau + 1,
            "{op} {regen:?}: no arc step ({knots} knots)"
        );
        assert!(
            rel.abs() < 3e-3 && rel < 2e-3,
            "{op} {regen:?} at {f} T0: {:+.3} %",
            100.0 * rel
        );
    }
}

/// A DP step has one u; the reference's q0'' and torque coefficients change inside it (at the
/// TOPP-RA grid points and the spline's knots), so limits checked only at the step's two nodes
/// let a traced trajectory exceed them in between (ur.swing at 1.02·T0 reached 100.2 % of the
/// shoulder's acceleration limit). Every transition is now checked at every path sample inside
/// its step; the traced trajectories, resampled at 0.25 ms and recomputed, keep every velocity,
/// acceleration and torque limit to the 0.05 % `cellc trajectory` marks.
#[test]
fn traced_trajectories_keep_every_limit_inside_their_steps() {
    let file = "tests/cells/exact-paths.cell";
    for op in ["ur.swing", "strong.heave"] {
        let s = scaling(file, op, 200, Regeneration::Bus, DpGrid::default());
        for f in [1.02, 1.1, 1.3] {
            let tr = trace::trace(&s, f * s.t0(), Strategy::Dynamic, 2.5e-4).expect("trace");
            let peaks = crate::peaks(&tr.table);
            for (joint, p) in s.robot.joints.iter().zip(&peaks) {
                let l = &joint.limits;
                for (what, peak, limit) in [
                    ("velocity", p[0], l.velocity),
                    ("acceleration", p[1], l.acceleration),
                    ("torque", p[2], l.torque),
                ] {
                    assert!(
                        peak <= limit * (1.0 + 5e-4),
                        "{op} at {f} T0: {} {what} {peak} over its limit {limit}",
                        joint.name
                    );
                }
            }
        }
    }
}
