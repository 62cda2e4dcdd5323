//! Dynamic time scaling: closed-form single joint, baselines, limits, convergence, traceback.
//!
//! The synthetic joint is a pure inertia J driven rest to rest over a distance D with copper
//! losses only (P = R/(K_T² K_R²) T², K_V = 0). Its time-optimal reference under an
//! acceleration limit A is bang-bang (T0 = 2√(D/A)); the energy-optimal motion in time t_f is
//! the cubic q(t) = D(3s² − 2s³), s = t/t_f, with E = 12 κ J² D² / t_f³ (minimise ∫T² dt with
//! T = J q̈). The cubic follows the reference's path with ν ≤ 1 and within the acceleration
//! limit whenever t_f ≥ √1.5 · T0, so there the DP's optimum must approach it.

use crate::model::{DpGrid, Regeneration};
use crate::scaling::dp::{self};
use crate::scaling::projected::{
    JointBounds, JointDrive, JointRow, PathSamples, SampleError, SampleLayout,
};
use crate::{DpData, DpModel};

const J: f64 = 0.5;
const D: f64 = 1.0;
const A: f64 = 2.0;

fn t0() -> f64 {
    2.0 * (D / A).sqrt()
}

fn exact(tf: f64) -> f64 {
    12.0 * J * J * D * D / tf.powi(3)
}

fn model(grid: DpGrid, torque_limit: f64) -> DpModel {
    let t0 = t0();
    // The bang-bang reference's acceleration flips at T0/2: a breakpoint.
    let layout = SampleLayout {
        steps: grid.n_tau,
        sub: dp::DEFAULT_SUB,
        breakpoints: vec![t0 / 2.0],
    };
    let samples = PathSamples::from_fn(
        t0,
        &layout,
        vec![JointDrive::from_motor(1.0, 1.0, 0.0, 1.0)],
        vec![JointBounds {
            acceleration: A,
            torque: torque_limit,
            ..JointBounds::UNLIMITED
        }],
        |tau, rows: &mut [JointRow]| -> Result<(), SampleError> {
            let (dq, ddq) = if tau <= t0 / 2.0 {
                (A * tau, A)
            } else {
                (A * (t0 - tau), -A)
            };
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

fn grid(n_tau: usize, n_nu: usize, n_t: usize) -> DpGrid {
    DpGrid {
        n_tau,
        n_nu,
        n_t,
        stretch: 5.0,
        refine: 0,
        nu_grading: 1.0,
    }
}

/// Largest relative error against the closed form at t_f = 2, 3, 4, 5 T0.
fn closed_form_error(g: DpGrid) -> f64 {
    let m = model(g, f64::INFINITY);
    let mut data = DpData::new(&m);
    let e = dp::energy_function(&m, &mut data, false);
    let d = m.durations();
    [2.0, 3.0, 4.0, 5.0]
        .iter()
        .map(|f| {
            let i = d
                .iter()
                .position(|&t| t >= f * m.t0 - 1e-9)
                .expect("in range");
            (e[i] / exact(d[i]) - 1.0).abs()
        })
        .fold(0.0, f64::max)
}

#[test]
fn single_inertia_matches_the_closed_form() {
    let m = model(grid(30, 120, 400), f64::INFINITY);
    let mut data = DpData::new(&m);
    let e = dp::energy_function(&m, &mut data, false);
    for (&tf, &ev) in m.durations().iter().zip(&e) {
        if tf < 1.5 * m.t0 {
            continue;
        }
        let x = exact(tf);
        // The DP optimises over a subset of the trajectories (piecewise-constant τ̈): never
        // meaningfully below the true optimum, and within 2.5 % of it on this grid.
        assert!(ev >= x * 0.995, "t_f = {tf}: DP {ev} below the optimum {x}");
        assert!(ev <= x * 1.025, "t_f = {tf}: DP {ev} vs closed form {x}");
    }
}

#[test]
fn time_optimal_end_and_linear_baseline() {
    let m = model(grid(30, 50, 186), f64::INFINITY);
    let mut data = DpData::new(&m);
    let e = dp::energy_function(&m, &mut data, false);
    // At T0 only ν ≡ 1 is feasible: the time-optimal energy κ J² A² T0 (T = J A throughout).
    let e0 = J * J * A * A * m.t0;
    assert!((e[0] / e0 - 1.0).abs() < 1e-6, "{} vs {e0}", e[0]);
    assert!((m.constant_nu_energy(1.0) / e0 - 1.0).abs() < 1e-9);
    // Linear scaling of a pure inertia: E_lin(t_f) = E(T0) (T0/t_f)³, and the DP never loses to
    // it (ν ≡ T0/t_f is one of its choices, up to grid rounding).
    for (&tf, &ev) in m.durations().iter().zip(&e) {
        let lin = m.constant_nu_energy(m.t0 / tf);
        let lin_exact = e0 * (m.t0 / tf).powi(3);
        assert!((lin / lin_exact - 1.0).abs() < 1e-9, "{lin} vs {lin_exact}");
        assert!(
            ev <= lin * 1.005 + 1e-12,
            "t_f = {tf}: dynamic {ev} > linear {lin}"
        );
    }
    // Strictly better where the cubic is reachable: 25 % less energy in the limit.
    let i = m
        .durations()
        .iter()
        .position(|&t| t >= 3.0 * m.t0)
        .expect("3 T0");
    assert!(e[i] < 0.85 * m.constant_nu_energy(m.t0 / m.durations()[i]));
}

#[test]
fn refining_each_axis_converges() {
    let base = closed_form_error(grid(30, 60, 400));
    let finer_nu = closed_form_error(grid(30, 120, 400));
    let finest_nu = closed_form_error(grid(30, 240, 400));
    assert!(
        finer_nu < base && finest_nu < finer_nu,
        "{base} {finer_nu} {finest_nu}"
    );
    let finer_t = closed_form_error(grid(30, 120, 1600));
    assert!(finer_t < finer_nu, "{finer_nu} {finer_t}");
    // N_tau refined with the other axes along (as in the paper's Fig. 6).
    let coarse_tau = closed_form_error(grid(15, 60, 200));
    assert!(finer_nu < coarse_tau, "{coarse_tau} {finer_nu}");
    assert!(finest_nu < 0.015, "{finest_nu}");
}

#[test]
fn torque_limit_holds_on_every_transition() {
    // The reference runs at the torque limit J·A; the traced optimum at 1.3·T0 must respect it
    // at both ends of every step.
    let limit = J * A;
    let m = model(grid(30, 60, 300), limit);
    let mut data = DpData::new(&m);
    let e = dp::energy_function(&m, &mut data, true);
    assert!(e.iter().skip(1).all(|v| v.is_finite()));
    let p = dp::best_profile(&m, &data, 1.3 * m.t0).expect("trace");
    assert!(
        (p.duration / (1.3 * m.t0) - 1.0).abs() < 1e-9,
        "{}",
        p.duration
    );
    let t0 = m.t0;
    let delta = m.delta;
    for k in 0..m.grid.n_tau {
        for (tau, nu) in [
            (k as f64 * delta, p.nu[k]),
            ((k + 1) as f64 * delta, p.nu[k + 1]),
        ] {
            let side = if k as f64 * delta + 1e-12 < t0 / 2.0 {
                1.0
            } else {
                -1.0
            };
            let dq = if tau <= t0 / 2.0 {
                A * tau
            } else {
                A * (t0 - tau)
            };
            let torque = J * (dq * p.u[k] + side * A * nu * nu);
            assert!(
                torque.abs() <= limit * (1.0 + 1e-6),
                "step {k}: |T| = {torque}"
            );
        }
    }
}

#[test]
fn traceback_reproduces_duration_and_energy() {
    let m = model(grid(30, 80, 300), f64::INFINITY);
    let mut data = DpData::new(&m);
    let e = dp::energy_function(&m, &mut data, true);
    for f in [1.2, 2.0, 3.3, 4.9] {
        let tf = f * m.t0;
        let p = dp::best_profile(&m, &data, tf).expect("trace");
        assert!(
            (p.duration / tf - 1.0).abs() < 1e-9,
            "{} vs {tf}",
            p.duration
        );
        assert!(p.nu.iter().all(|&v| (0.0..=1.0).contains(&v)));
        // The path's own step costs are at most the energy function (interpolated at t_f) plus
        // 1 % — the traceback re-minimises at off-grid states, so it may do better — and, being
        // a real trajectory, not below the true optimum where the cubic is reachable.
        let d = m.durations();
        let i = d.iter().position(|&t| t >= tf - 1e-9).expect("grid").max(1);
        let w = (tf - d[i - 1]) / (d[i] - d[i - 1]);
        let ef = (1.0 - w) * e[i - 1] + w * e[i];
        assert!(
            p.path_energy <= ef * 1.01,
            "t_f = {tf}: path {} vs E* {ef}",
            p.path_energy
        );
        if f >= 1.5 {
            assert!(
                p.path_energy >= exact(tf) * 0.995,
                "t_f = {tf}: {}",
                p.path_energy
            );
        }
    }
}

#[test]
fn bad_grids_are_errors() {
    use dp::{Allowed, DpError, GridParameter};
    let e = DpModel::check_grid(&grid(0, 50, 100)).unwrap_err();
    assert_eq!(
        e,
        DpError::BadGrid {
            parameter: GridParameter::NTau,
            value: 0.0,
            allowed: Allowed::between(1.0, 100_000.0),
        }
    );
    assert_eq!(
        e.to_string(),
        "invalid DP grid: N_tau must be between 1 and 100000, got 0"
    );
    let e = DpModel::check_grid(&grid(30, 1, 100)).unwrap_err();
    assert!(matches!(
        e,
        DpError::BadGrid {
            parameter: GridParameter::NNu,
            ..
        }
    ));
    let e = DpModel::check_grid(&DpGrid {
        stretch: 1.0,
        ..grid(30, 50, 100)
    })
    .unwrap_err();
    assert_eq!(
        e.to_string(),
        "invalid DP grid: stretch must be greater than 1 (and at most 1000), got 1"
    );
    assert!(matches!(
        DpModel::check_grid(&grid(100_000, 10_000, 1_000)),
        Err(DpError::TooLarge { .. })
    ));
    assert!(
        DpModel::check_grid(&DpGrid {
            stretch: 1.0,
            ..grid(30, 50, 100)
        })
        .is_err()
    );
    assert!(
        DpModel::check_grid(&DpGrid {
            stretch: f64::NAN,
            ..grid(30, 50, 100)
        })
        .is_err()
    );
}

// ---- A six-axis operation: Puma 560 of examples/one-robot.cell -------------------------------

use crate::OperationScaling;
use crate::Strategy;
use crate::model::Cell;
use crate::scaling::trace;

fn cell() -> Cell {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/one-robot.cell");
    crate::load_file(&path).expect("example loads").0
}

fn carry(regen: Regeneration) -> OperationScaling {
    let mut c = cell();
    c.settings.regeneration = regen;
    let op = c.find_op("puma.carry").expect("puma.carry");
    OperationScaling::with_method(&c, op, DpGrid::default(), crate::model::EnergyMethod::Dp)
        .expect("scaling model")
}

#[test]
fn robot_dp_never_loses_to_linear_scaling() {
    let s = carry(Regeneration::Bus);
    let whole = &s.dp().expect("dp").whole;
    let mut data = DpData::new(whole);
    let raw = dp::forward(whole, &mut data, false);
    let d = whole.durations();
    for (&tf, &e) in d.iter().zip(&raw) {
        let lin = s.linear().energy(s.t0() / tf);
        if tf >= 1.1 * s.t0() {
            assert!(e.is_finite(), "t_f = {tf}: DP infeasible");
        }
        // Near T0 the lateness grid cannot follow ν slightly below 1 (the DP is pessimistic
        // there, and the energy function takes the linear value); from 1.25 T0 on, the DP alone
        // must match or beat linear scaling within 0.5 %.
        if tf >= 1.25 * s.t0() {
            assert!(e <= lin * 1.005, "t_f = {tf}: DP {e} vs linear {lin}");
        }
    }
}

#[test]
fn robot_time_optimal_energy_matches_an_independent_integration() {
    let s = carry(Regeneration::Bus);
    let c = s.curves().expect("curves");
    // Independent: RNEA + motor model on q0 sampled every 0.5 ms, trapezoidal rule.
    let table = crate::evaluate(
        &s.robot,
        crate::sample(&s.reference, 5e-4),
        Regeneration::Bus,
    );
    let e = table.energy.bus;
    assert!(
        (c.dynamic[0] / e - 1.0).abs() < 0.005,
        "{} vs {e}",
        c.dynamic[0]
    );
    // J is stored in f32: equal to 1e-6.
    assert!((c.dynamic[0] / c.linear[0] - 1.0).abs() < 1e-6);
    assert_eq!(c.none[0], c.linear[0]);
    // No scaling grows exactly by the holding power.
    let n = c.durations.len() - 1;
    let slope = (c.none[n] - c.none[0]) / (c.durations[n] - c.durations[0]);
    assert!((slope - c.hold_power_end).abs() < 1e-9 * (1.0 + slope.abs()));
    assert!(c.hold_power_end > 0.0);
}

#[test]
fn robot_traced_trajectories_keep_duration_and_energy() {
    let s = carry(Regeneration::Bus);
    for f in [1.3, 2.0, 3.5] {
        let tf = f * s.t0();
        for strategy in [Strategy::Dynamic, Strategy::Linear] {
            let t = trace::trace(&s, tf, strategy, 0.002).expect("trace");
            assert!(
                (t.duration / tf - 1.0).abs() < 1e-6,
                "{} vs {tf}",
                t.duration
            );
            let last = *t.table.motion.t.last().expect("samples");
            assert!((last - tf).abs() < 1e-9);
            // Independent energy (RNEA + eq. 7 on the samples) within 1 % of the DP's.
            assert!(
                t.rel_diff.abs() < 0.01,
                "{strategy:?} at {f} T0: {} vs {} ({:+.3} %)",
                t.energy,
                t.predicted,
                100.0 * t.rel_diff
            );
            // Starts and ends at rest on the reference's end poses.
            let qd_end = t.table.motion.qd.last().expect("samples");
            assert!(qd_end.iter().all(|v| v.abs() < 1e-6), "{qd_end:?}");
        }
    }
}

#[test]
fn long_traces_pay_coulomb_friction_from_the_first_step() {
    // puma.reach moves joints with Coulomb friction from rest. The DP's coefficients at the
    // rest ends carry the friction of the direction of motion; with sign(0) = 0 there, the
    // optimum at long durations crept over the first sub-step and its trajectory, recomputed
    // through RNEA, cost 3.7 % more than the DP claimed at 4.75·T0.
    let c = cell();
    let op = c.find_op("puma.reach").expect("puma.reach");
    let s =
        OperationScaling::with_method(&c, op, DpGrid::default(), crate::model::EnergyMethod::Dp)
            .expect("scaling model");
    let t0 = s.t0();
    for f in [3.0, 4.0, 4.75] {
        let tr = trace::trace(&s, f * t0, Strategy::Dynamic, 0.004).expect("trace");
        assert!(
            tr.rel_diff.abs() < 0.01,
            "{f} T0: recomputed {} vs DP {} ({:+.3} %)",
            tr.energy,
            tr.predicted,
            100.0 * tr.rel_diff
        );
        let lin = trace::trace(&s, f * t0, Strategy::Linear, 0.004).expect("linear");
        assert!(
            tr.energy <= lin.energy * 1.005,
            "{f} T0: {} vs linear {}",
            tr.energy,
            lin.energy
        );
    }
}

#[test]
fn regeneration_models_are_ordered() {
    // Σ P ≤ max(Σ P, 0) ≤ Σ max(P, 0) pointwise, so the energies are ordered at every t_f.
    let full = carry(Regeneration::Full);
    let bus = carry(Regeneration::Bus);
    let none = carry(Regeneration::None);
    for f in [1.0, 2.0, 4.0] {
        let nu = 1.0 / f;
        let (a, b, c) = (
            full.linear().energy(nu),
            bus.linear().energy(nu),
            none.linear().energy(nu),
        );
        assert!(a <= b + 1e-9 && b <= c + 1e-9, "{a} {b} {c}");
    }
}

/// `c`'s dynamic energy function at `t` (linear in between).
fn dynamic_at(c: &crate::EnergyCurves, t: f64) -> f64 {
    crate::interp_at(&c.durations, &c.dynamic, t)
}

#[test]
fn default_grid_matches_a_high_resolution_run() {
    // The default grid (40/60/1600, three refinement runs near T0) against 160/120/3200 with
    // the same refinement (4× N_τ, 2× N_ν, half the lateness step in every run), puma.carry,
    // bus regeneration: within 0.5 % over the whole range. (docs/scaling.md has the comparison
    // with still finer runs.)
    let coarse = carry(Regeneration::Bus);
    let mut c = cell();
    c.settings.regeneration = Regeneration::Bus;
    let op = c.find_op("puma.carry").expect("puma.carry");
    let fine_grid = DpGrid {
        n_tau: 160,
        n_nu: 120,
        n_t: 2 * (DpGrid::default().n_t - 1) + 1,
        ..DpGrid::default()
    };
    let fine = OperationScaling::with_method(&c, op, fine_grid, crate::model::EnergyMethod::Dp)
        .expect("fine model");
    let (ec, ef) = (
        coarse.curves().expect("curves"),
        fine.curves().expect("curves"),
    );
    let t0 = coarse.t0();
    assert!((ec.durations[0] / t0 - 1.0).abs() < 1e-12);
    let mut worst = (0.0f64, 0.0);
    for (&tf, &e) in ec.durations.iter().zip(&ec.dynamic) {
        let rel = e / dynamic_at(&ef, tf) - 1.0;
        if rel.abs() > worst.0.abs() {
            worst = (rel, tf / t0);
        }
    }
    assert!(
        worst.0.abs() < 0.005,
        "largest difference {:+.3} % at {:.4} T0",
        100.0 * worst.0,
        worst.1
    );
    // The refinement runs matter: the single run alone is more than 1 % off just above T0.
    let single = OperationScaling::with_method(
        &c,
        op,
        DpGrid {
            refine: 0,
            ..DpGrid::default()
        },
        crate::model::EnergyMethod::Dp,
    )
    .expect("single run")
    .curves()
    .expect("curves");
    let at = 1.01 * t0;
    assert!(
        dynamic_at(&single, at) > 1.01 * dynamic_at(&ef, at),
        "{} vs {}",
        dynamic_at(&single, at),
        dynamic_at(&ef, at)
    );
}

#[test]
fn robot_traces_just_above_t0_realise_the_energy_function() {
    // Just above T0, where the refinement runs decide the energy function: the trace (from the
    // run the function takes its value from) has the requested duration (its first step needs
    // ν_0 ≤ 1, which fails if the DP claims lateness it cannot reach), and its own step costs,
    // summed along the exact profile, realise the energy function within 0.5 %; the resampled
    // trajectory's energy, recomputed through RNEA, within 1 %.
    let s = carry(Regeneration::Bus);
    let c = s.curves().expect("curves");
    let t0 = s.t0();
    for f in [1.002, 1.005, 1.01, 1.03, 1.08] {
        let tf = f * t0;
        let e = dynamic_at(&c, tf);
        let (run, data) = s.dp().expect("dp").run_at(tf);
        let p = dp::best_profile(run, &data, tf).expect("trace");
        assert!(
            (p.duration / tf - 1.0).abs() < 1e-9,
            "{} vs {tf}",
            p.duration
        );
        assert!(p.nu.iter().all(|&v| (0.0..=1.0).contains(&v)));
        assert!(
            (p.path_energy / e - 1.0).abs() < 0.005,
            "{f} T0: path {} vs E* {e}",
            p.path_energy
        );
        // Strictly better than linear scaling there: the traced profile is the DP's own.
        assert!(e < s.linear().energy(t0 / tf), "{f} T0");
        let tr = trace::trace(&s, tf, Strategy::Dynamic, 0.004).expect("trace");
        assert!(tr.rel_diff.abs() < 0.01, "{f} T0: {:+.4}", tr.rel_diff);
    }
}
