//! The exact solver (`scaling::exact`) against closed forms, identities and independent
//! re-simulation; the DP against the exact solver.
//!
//! Closed form: a pure inertia J driven rest to rest over D with copper losses only
//! (P = κ T², κ = R/(K_T² K_R²)). Its time-optimal reference under an acceleration limit A is
//! bang-bang (T0 = 2√(D/A)); the least energy in time t_f is the cubic's, E = 12 κ J² D²/t_f³,
//! which follows the path with ν ≤ 1 and within the limit whenever t_f ≥ √1.5 · T0.

use cellc::model::{OpId, Regeneration};
use cellc::scaling::OperationScaling;
use cellc::scaling::exact::{self, ExactModel, ExactOptions, ExactPath};
use cellc::scaling::projected::{JointBounds, JointDrive, JointRow};

const J: f64 = 0.5;
const D: f64 = 1.0;
const A: f64 = 2.0;

fn t0() -> f64 {
    2.0 * (D / A).sqrt()
}

/// The bang-bang reference of the pure inertia, as eq. (5) rows; `emf` adds a back-emf term.
fn inertia(regen: Regeneration, emf: f64, opts: &ExactOptions) -> ExactModel {
    let t0 = t0();
    let path = ExactPath {
        t0,
        breakpoints: vec![t0 / 2.0],
        n_tau: 40,
        drives: vec![JointDrive { copper: 1.0, emf }],
        bounds: vec![JointBounds {
            acceleration: A,
            ..JointBounds::UNLIMITED
        }],
        hold: (0.0, 0.0),
        regen,
    };
    ExactModel::from_fn(path, opts, |tau, rows: &mut [JointRow]| {
        let (dq, ddq) = if tau < t0 / 2.0 {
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
    })
    .expect("model")
}

#[test]
fn pure_inertia_matches_the_closed_form() {
    let opts = ExactOptions::default();
    let m = inertia(Regeneration::Full, 0.0, &opts);
    for f in [1.25, 1.5, 2.0, 3.0, 5.0] {
        let tf = f * t0();
        let sol = m.solve(tf, &opts).expect("solve");
        let x = 12.0 * J * J * D * D / tf.powi(3);
        assert!(
            (sol.energy / x - 1.0).abs() < 2e-4,
            "t_f = {f} T0: exact {} vs closed form {x}",
            sol.energy
        );
        // dE/dt_f of the closed form: −3E/t_f.
        let slope = -3.0 * x / tf;
        assert!(
            (sol.slope / slope - 1.0).abs() < 5e-3,
            "t_f = {f} T0: slope {} vs {slope}",
            sol.slope
        );
        assert!(sol.lower_bound <= sol.energy && sol.lower_bound > sol.energy * (1.0 - 1e-6));
        assert!((sol.motion_duration / tf - 1.0).abs() < 1e-6);
    }
    // At T0 only the reference itself is feasible: κ J² A² T0.
    let sol = m.solve(t0() * (1.0 + 1e-9), &opts).expect("T0");
    let e0 = J * J * A * A * t0();
    assert!(
        (sol.energy / e0 - 1.0).abs() < 1e-4,
        "{} vs {e0}",
        sol.energy
    );
}

#[test]
fn regeneration_modes_are_ordered_and_equal_without_regeneration() {
    let opts = ExactOptions::default();
    let tf = 1.5 * t0();
    // Without back-emf the power is κT² ≥ 0: all three models agree.
    let e: Vec<f64> = [Regeneration::Full, Regeneration::Bus, Regeneration::None]
        .iter()
        .map(|&r| {
            inertia(r, 0.0, &opts)
                .solve(tf, &opts)
                .expect("solve")
                .energy
        })
        .collect();
    assert!(
        (e[1] / e[0] - 1.0).abs() < 1e-5 && (e[2] / e[0] - 1.0).abs() < 1e-5,
        "{e:?}"
    );
    // With back-emf, braking regenerates: full ≤ bus ≤ none, and full is the mechanical work
    // identity: Σ emf T q̇ dt over a rest-to-rest motion of a pure inertia is emf·ΔKE = 0.
    let e: Vec<f64> = [Regeneration::Full, Regeneration::Bus, Regeneration::None]
        .iter()
        .map(|&r| {
            inertia(r, 2.0, &opts)
                .solve(tf, &opts)
                .expect("solve")
                .energy
        })
        .collect();
    let x = 12.0 * J * J * D * D / tf.powi(3);
    assert!(
        (e[0] / x - 1.0).abs() < 2e-4,
        "full {} vs copper-only {x}",
        e[0]
    );
    assert!(
        e[0] <= e[1] * (1.0 + 1e-7) && e[1] <= e[2] * (1.0 + 1e-7),
        "{e:?}"
    );
    assert!(e[2] > 1.05 * e[0], "none should pay for braking: {e:?}");
}

fn load(path: &str) -> cellc::model::Cell {
    cellc::lower::load_file(std::path::Path::new(path))
        .map_err(|_| "cell does not load")
        .expect("cell")
        .0
}

fn op(cell: &cellc::model::Cell, name: &str) -> OpId {
    OpId(
        cell.operations
            .iter()
            .position(|o| o.qualified_name() == name)
            .expect("operation"),
    )
}

#[test]
fn exact_trajectory_recomputes_to_its_energy_on_a_puma() {
    let cell = load("examples/one-robot.cell");
    let s = OperationScaling::new(&cell, op(&cell, "puma.carry"), cell.settings.dp).expect("op");
    let opts = ExactOptions::default();
    let m = ExactModel::new(&s, &opts).expect("model");
    for f in [1.05, 1.5, 2.5] {
        let sol = m.solve(f * s.dp.t0, &opts).expect("solve");
        let tr = exact::trace(&s, &sol, 0.25e-3);
        assert!(
            tr.rel_diff.abs() < 1e-3,
            "t_f = {f} T0: exact {} J, recomputed {} J",
            sol.energy,
            tr.energy
        );
        assert!(sol.lower_bound <= sol.energy);
        // The trajectory keeps the limits (the solver's rows at every segment end).
        let peaks = cellc::trajectory::export::peaks(&tr.table);
        for (j, (p, b)) in peaks.iter().zip(s.robot.joint_bounds()).enumerate() {
            assert!(
                p[0] <= b.velocity * (1.0 + 1e-6),
                "joint {j}: {} > {}",
                p[0],
                b.velocity
            );
            // Acceleration is kept at the segment ends; between them it may bend a little.
            assert!(
                p[1] <= b.acceleration * 1.02,
                "joint {j}: {} > {}",
                p[1],
                b.acceleration
            );
        }
    }
}
