//! The exact solver (`scaling::exact`) against closed forms, identities and independent
//! re-simulation; the DP against the exact solver.
//!
//! Closed form: a pure inertia J driven rest to rest over D with copper losses only
//! (P = κ T², κ = R/(K_T² K_R²)). Its time-optimal reference under an acceleration limit A is
//! bang-bang (T0 = 2√(D/A)); the least energy in time t_f is the cubic's, E = 12 κ J² D²/t_f³,
//! which follows the path with ν ≤ 1 and within the limit whenever t_f ≥ √1.5 · T0.

use crate::OperationScaling;
use crate::model::{OpId, Regeneration};
use crate::scaling::exact::model::ExactPath;
use crate::scaling::projected::{JointBounds, JointDrive, JointRow};
use crate::{ExactModel, ExactOptions};

const J: f64 = 0.5;
const D: f64 = 1.0;
const A: f64 = 2.0;

/// The operations of `tests/cells/exact-paths.cell`.
const TEST_PATHS: [&str; 7] = [
    "puma.sweep",
    "puma.lift",
    "puma.creep",
    "puma.back",
    "strong.heave",
    "ur.swing",
    "ur.back",
];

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

/// The exact method's points (the banded barrier method) on the pure inertia: every point on
/// the closed form, with its slope, and the curve's chords within the sweep's tolerance.
#[test]
fn exact_method_points_lie_on_the_closed_form() {
    use crate::scaling::exact::barrier::{Barrier, CurveOptions};
    let opts = ExactOptions::default();
    let m = inertia(Regeneration::Full, 0.0, &opts);
    let pts = Barrier::new(&m)
        .curve(&CurveOptions::default())
        .expect("curve");
    // Copper losses only: slowing down always saves, so the sweep runs past 5·T0.
    assert!(pts.last().expect("points").duration >= 5.0 * t0());
    let mut checked = 0;
    for p in pts.iter().filter(|p| p.duration >= 1.25 * t0()) {
        let x = 12.0 * J * J * D * D / p.duration.powi(3);
        assert!(
            (p.energy / x - 1.0).abs() < 2e-4,
            "T = {}: {} vs closed form {x}",
            p.duration,
            p.energy
        );
        let slope = -3.0 * x / p.duration;
        assert!(
            (p.slope / slope - 1.0).abs() < 5e-3,
            "T = {}: slope {} vs {slope}",
            p.duration,
            p.slope
        );
        checked += 1;
    }
    assert!(checked >= 5, "{checked} points from 1.25·T0");
    // Between points the chord stays within 0.05 % of the curve (checked at midpoints).
    for w in pts.windows(2).filter(|w| w[0].duration >= 1.25 * t0()) {
        let t = 0.5 * (w[0].duration + w[1].duration);
        let chord = 0.5 * (w[0].energy + w[1].energy);
        let x = 12.0 * J * J * D * D / t.powi(3);
        assert!(
            chord >= x * (1.0 - 2e-4) && chord <= x * (1.0 + 5e-4),
            "{t}: {chord} vs {x}"
        );
    }
}

/// Every centring of the sweep reaches its tolerance on the test paths in every mode: none
/// ends on the line search's "no progress" or the step limit (`Barrier::stalls`). A stalled
/// point's slope is not −λ, so the chord–tangent bounds built on it would not hold (an idle
/// limit row left within rounding of its limit once stalled `ur.swing` under `none`, and every
/// later point with it).
#[test]
fn sweeps_converge_on_the_test_paths() {
    use crate::scaling::exact::barrier::{Barrier, CurveOptions};
    use rayon::prelude::*;
    let names = TEST_PATHS;
    let modes = [Regeneration::Full, Regeneration::Bus, Regeneration::None];
    let jobs: Vec<(&str, Regeneration)> = names
        .iter()
        .flat_map(|&n| modes.iter().map(move |&r| (n, r)))
        .collect();
    let stalls: Vec<(&str, Regeneration, usize, usize)> = jobs
        .par_iter()
        .map(|&(name, regen)| {
            let mut cell = load("tests/cells/exact-paths.cell");
            cell.settings.regeneration = regen;
            let s = OperationScaling::new(&cell, op(&cell, name), cell.settings.dp).expect("op");
            let m = s.exact_model(&ExactOptions::default()).expect("model");
            let mut b = Barrier::new(&m);
            let opts = CurveOptions {
                stretch: s.grid().stretch,
                ..CurveOptions::default()
            };
            let pts = b.curve(&opts).expect("curve");
            (name, regen, b.stalls, pts.len())
        })
        .collect();
    for (name, regen, n, points) in stalls {
        assert!(points >= 10, "{name} {regen:?}: {points} points");
        assert_eq!(n, 0, "{name} {regen:?}: {n} stalled centrings");
    }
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

fn load(path: &str) -> crate::model::Cell {
    crate::load_file(std::path::Path::new(path))
        .map_err(|_| "cell does not load")
        .expect("cell")
        .0
}

fn op(cell: &crate::model::Cell, name: &str) -> OpId {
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
    let m = s.exact_model(&opts).expect("model");
    for f in [1.05, 1.5, 2.5] {
        let sol = m.solve(f * s.t0(), &opts).expect("solve");
        let tr = crate::trace_solution(&s, &sol, 0.25e-3);
        assert!(
            tr.rel_diff.abs() < 1e-3,
            "t_f = {f} T0: exact {} J, recomputed {} J",
            sol.energy,
            tr.energy
        );
        assert!(sol.lower_bound <= sol.energy);
        // The trajectory keeps the limits (the solver's rows at every segment end).
        let peaks = crate::peaks(&tr.table);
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

/// One duration of [`dp_against_exact`]: t_f/T0, the DP's value, the exact energy, its lower
/// bound, whether the duration row binds there, and the exact method's value.
type Point = (f64, f64, f64, f64, bool, f64);

/// The default DP energy function against the exact optimum on one operation.
fn dp_against_exact(cell: &crate::model::Cell, name: &str) -> Vec<Point> {
    let dp = crate::model::EnergyMethod::Dp;
    let mut s =
        OperationScaling::with_method(cell, op(cell, name), cell.settings.dp, dp).expect("op");
    let c = s.curves().expect("curves");
    s.use_exact().expect("exact model");
    let e = s.curves().expect("exact method");
    let opts = ExactOptions::default();
    let m = s.exact_model(&opts).expect("model");
    [1.02, 1.1, 1.3, 1.6, 2.2, 3.5]
        .iter()
        .map(|&f| {
            let tf = f * s.t0();
            let dp = crate::interp_at(&c.durations, &c.dynamic, tf);
            let ex = crate::interp_at(&e.durations, &e.dynamic, tf);
            let x = m.solve(tf, &opts).expect("exact");
            let binds = x.motion_duration >= tf * (1.0 - 1e-4);
            (f, dp, x.energy, x.lower_bound, binds, ex)
        })
        .collect()
}

/// Checks the DP on every test path of `tests/cells/exact-paths.cell` under `regen`: where the
/// duration row binds, within `[−below, +above]` of the exact optimum; where the motion ends
/// early (slowing down costs more than holding still, so the fixed-duration problem is not
/// convex), between the certified lower bound and the exact motion-then-hold energy plus
/// `above`. A floor of 0.01 J keeps near-zero regenerative motions meaningful.
fn check_paths(regen: Regeneration, above: f64, below: f64) {
    use rayon::prelude::*;
    let mut cell = load("tests/cells/exact-paths.cell");
    cell.settings.regeneration = regen;
    let names = TEST_PATHS;
    let rows: Vec<(&str, Vec<Point>)> = names
        .par_iter()
        .map(|&n| (n, dp_against_exact(&cell, n)))
        .collect();
    for (name, rows) in rows {
        for (f, dp, x, lb, binds, ex) in rows {
            // The exact method (`energy_method exact`): the issue's +0.5 % / −0.2 %, measured
            // within +0.01 % / −0.001 % where the duration binds; never below the bound.
            if binds {
                assert!(
                    ex >= x * (1.0 - 2e-4) - 1e-4 && ex <= x * (1.0 + 1e-3) + 1e-4,
                    "{regen:?} {name} at {f} T0: exact method {ex:.5} J against Clarabel's {x:.5} J"
                );
            } else {
                assert!(
                    ex >= lb * (1.0 - 2e-4) - 1e-4 && ex <= x * (1.0 + 1e-3) + 1e-4,
                    "{regen:?} {name} at {f} T0: exact method {ex:.5} J outside [{lb:.5}, {x:.5}] J"
                );
            }
            let floor = 0.01;
            let lo = if binds {
                x * (1.0 - below)
            } else {
                lb * (1.0 - below)
            };
            assert!(
                dp >= lo - floor,
                "{regen:?} {name} at {f} T0: DP {dp:.4} J below {lo:.4} J (exact {x:.4}, bound {lb:.4})"
            );
            assert!(
                dp <= x * (1.0 + above) + floor,
                "{regen:?} {name} at {f} T0: DP {dp:.4} J above the exact {x:.4} J by more than {above}"
            );
        }
    }
}

#[test]
fn default_dp_against_the_exact_optimum_full() {
    check_paths(Regeneration::Full, 0.005, 0.002);
}

/// Under `bus` the DP stays up to 1.4 % above the optimum just above T0 (ur.back at 1.02·T0),
/// from 2.8 % before the singular-arc transitions (docs/scaling.md, "Against the exact
/// optimum"): most of what is left is where the optimum switches onto the zero-power arc inside
/// a DP step. Measured, not the target: issue 10 asks for 0.5 %.
#[test]
fn default_dp_against_the_exact_optimum_bus() {
    check_paths(Regeneration::Bus, 0.015, 0.002);
}

/// Under `none` the same holds per joint: up to 1.4 % (ur.back at 1.02·T0).
#[test]
fn default_dp_against_the_exact_optimum_none() {
    check_paths(Regeneration::None, 0.015, 0.002);
}

/// The exact method's exported trajectories (`cellc trajectory --method exact`): resampled at
/// 0.25 ms and recomputed through RNEA and the motor model, within 0.2 % of the energy
/// function's value at that duration (the criterion), and of exactly that duration.
#[test]
fn exact_method_trajectories_recompute_to_their_energy() {
    use crate::{Strategy, trace};
    let mut cell = load("tests/cells/exact-paths.cell");
    for (regen, name) in [
        (Regeneration::Bus, "ur.swing"),
        (Regeneration::None, "puma.lift"),
        (Regeneration::Full, "strong.heave"),
    ] {
        cell.settings.regeneration = regen;
        cell.settings.energy_method = crate::model::EnergyMethod::Exact;
        let s = OperationScaling::new(&cell, op(&cell, name), cell.settings.dp).expect("op");
        let c = s.curves().expect("curves");
        for f in [1.05, 1.3, 2.5] {
            let tf = f * s.t0();
            let tr = trace(&s, tf, Strategy::Dynamic, 0.25e-3).expect("trace");
            let e = crate::interp_at(&c.durations, &c.dynamic, tf);
            assert!(
                tr.rel_diff.abs() < 2e-3,
                "{regen:?} {name} at {f} T0: predicted {} J, recomputed {} J",
                tr.predicted,
                tr.energy
            );
            // The function's value is its points' chord: at or above the trajectory's optimum.
            assert!(
                tr.predicted <= e * (1.0 + 1e-6) && tr.predicted >= e * (1.0 - 1e-3),
                "{regen:?} {name} at {f} T0: trajectory {} J, energy function {e} J",
                tr.predicted
            );
            assert!((tr.duration - tf).abs() < 1e-9 * tf);
        }
    }
}

#[test]
fn the_test_paths_are_what_they_claim() {
    let cell = load("tests/cells/exact-paths.cell");
    let reference = |name: &str| {
        let id = op(&cell, name);
        let robot = crate::RobotModel::from_robot(cell.robot(cell.op(id).robot)).expect("robot");
        let r = crate::reference(&cell, id, &robot).expect("reference");
        let table = crate::evaluate(&robot, crate::sample(&r, 1e-3), cell.settings.regeneration);
        (robot, table)
    };
    // strong.heave: the time-optimal reference runs at a torque limit.
    let (robot, table) = reference("strong.heave");
    let peaks = crate::peaks(&table);
    let bound = peaks
        .iter()
        .zip(robot.joint_bounds())
        .any(|(p, b)| p[2] >= 0.97 * b.torque);
    assert!(
        bound,
        "no joint of strong.heave reaches its torque limit: {peaks:?}"
    );
    // puma.lift: joints 1, 4 and 6 stand still.
    let (_, table) = reference("puma.lift");
    let peaks = crate::peaks(&table);
    for j in [0, 3, 5] {
        assert!(peaks[j][0] < 1e-12, "joint {} moves: {:?}", j + 1, peaks[j]);
    }
    // puma.creep: at the longest duration, holding still is most of the energy.
    let dp = crate::model::EnergyMethod::Dp;
    let s = OperationScaling::with_method(&cell, op(&cell, "puma.creep"), cell.settings.dp, dp)
        .expect("op");
    let c = s.curves().expect("curves");
    let (tf, e) = (
        c.durations[c.durations.len() - 1],
        c.dynamic[c.dynamic.len() - 1],
    );
    let hold = c.hold_power_end * (tf - c.t0);
    assert!(hold > 0.5 * e, "holding {hold} J of {e} J");
}

/// The default (exact) scaling of `id`, its energy function at `f`·T0, and the DP's there.
fn exact_and_dp(cell: &crate::model::Cell, id: OpId, f: f64) -> (OperationScaling, f64, f64) {
    let s = OperationScaling::new(cell, id, cell.settings.dp).expect("op");
    let tf = f * s.t0();
    let c = s.curves().expect("curves");
    let e = crate::interp_at(&c.durations, &c.dynamic, tf);
    let dp = crate::model::EnergyMethod::Dp;
    let c = OperationScaling::with_method(cell, id, cell.settings.dp, dp)
        .expect("op")
        .curves()
        .expect("curves");
    let d = crate::interp_at(&c.durations, &c.dynamic, tf);
    (s, e, d)
}

/// The trajectory exported at `tf` takes `tf`, recomputes (RNEA) within 0.2 % of its
/// predicted energy, and that is the energy function's `e`; returns its profile.
fn exported_at(s: &OperationScaling, tf: f64, e: f64) -> crate::NuProfile {
    use crate::{Strategy, trace};
    let tr = trace(s, tf, Strategy::Dynamic, 0.5e-3).expect("trace");
    assert!((tr.duration - tf).abs() < 1e-9 * tf);
    assert!(
        tr.rel_diff.abs() < 2e-3,
        "{} J vs {} J",
        tr.predicted,
        tr.energy
    );
    assert!((tr.predicted - e).abs() <= 1e-3 * e);
    tr.profile.expect("profile")
}

/// Beyond T* the exact method follows slower motions where the path passes poses that are
/// cheaper to hold than its end (puma.lift, `bus`: T* ≈ 1.5·T0, the end pose holds at 10.5 W,
/// the start at 6.2 W): at 2.5·T0 its value is well below finishing at T* and holding still,
/// not above the DP's (which creeps too) by more than 0.2 %, and the exported motion takes the
/// whole 2.5·T0 and recomputes to its energy.
#[test]
fn beyond_t_star_slower_motions_beat_finishing_and_holding() {
    let cell = load("tests/cells/exact-paths.cell");
    let (s, e, d) = exact_and_dp(&cell, op(&cell, "puma.lift"), 2.5);
    let (_, pts) = s.exact_points().expect("points");
    let star = pts
        .iter()
        .find(|p| p.slope == 0.0)
        .expect("T* within the range");
    let creep = pts.iter().filter(|p| p.slope > 0.0).count();
    assert!(creep >= 3, "{creep} points beyond T*");
    let tf = 2.5 * s.t0();
    let finish = star.energy + s.holding_powers().1 * (tf - star.duration);
    assert!(
        e < 0.95 * finish,
        "{e} J against {finish} J finishing at T* and holding"
    );
    assert!(e <= d * (1.0 + 2e-3), "exact method {e} J, DP {d} J");
    let p = exported_at(&s, tf, e);
    assert!(
        p.wait < 1e-6 * tf && (p.duration - tf).abs() < 1e-6 * tf,
        "the motion lasts {} s after {} s of {tf} s",
        p.duration,
        p.wait
    );
}

/// Where the start pose holds cheaper than the end pose (r4.out of the four-robot cell: 50.7
/// W against 60.4 W), a long duration is cheapest waiting at the start first: at 4·T0 the
/// exact method's value is not above the DP's (whose slow motions wait near the start), the
/// exported trajectory waits, takes the whole duration and recomputes to its energy.
#[test]
fn long_motions_wait_at_the_start_where_it_holds_cheaper() {
    let cell = load("examples/four-robot-cell.cell");
    let (s, e, d) = exact_and_dp(&cell, op(&cell, "r4.out"), 4.0);
    let (start, end) = s.holding_powers();
    assert!(start < end, "{start} W at the start, {end} W at the end");
    assert!(e <= d * (1.0 + 1e-3), "exact method {e} J, DP {d} J");
    let tf = 4.0 * s.t0();
    let p = exported_at(&s, tf, e);
    assert!(p.wait > 0.5 * s.t0(), "waits {} s", p.wait);
    assert!((p.wait + p.duration - tf).abs() < 1e-6 * tf);
}
