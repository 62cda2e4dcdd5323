//! The public robotic-cell benchmark (Bukata et al., IEEE TII 2017): import, the cyclic MILP
//! and its checker.
//!
//! - Each new construct against a brute force on a cell small enough to enumerate
//!   (`tests/fixtures/datasets/`): every discrete choice (location, power mode, movement, order
//!   of activities) is enumerated, and the continuous rest solved exactly by its optimality
//!   conditions (a separable convex allocation, bisection on the multiplier), independently of
//!   the MILP; collisions across the period and hand-over compatibility by enumeration.
//! - The Škoda instances (`../shared/datasets`, skipped with a note when absent) against the
//!   figures the published tool reports.

use std::path::{Path, PathBuf};

use cellc::SolveStatus;
use cellc::model::PwlTolerance;
use cellc::model::cyclic::CyclicCell;
use cellc::{CyclicOptions, CyclicResult, parse_dataset};

fn fixture(name: &str) -> String {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/datasets")
        .join(name);
    std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

fn cell_of(name: &str, text: String) -> CyclicCell {
    match parse_dataset(name, text) {
        Ok(mut d) => d.instances.remove(0),
        Err(e) => panic!("{name}: {:?}", e.diagnostics),
    }
}

fn tight() -> CyclicOptions {
    CyclicOptions {
        tolerance: PwlTolerance::Relative(1e-6),
        ..CyclicOptions::default()
    }
}

fn solved(cell: &CyclicCell, opts: &CyclicOptions) -> (CyclicResult, f64) {
    let r = cellc::solve_cyclic(cell, opts).expect("solves");
    assert_eq!(r.status, SolveStatus::Optimal, "{}", cell.name);
    let check = r.check.clone().expect("a schedule");
    assert!(check.ok(), "{}: {:?}", cell.name, check.violations);
    // The true energy of the schedule never exceeds the PWL objective (chords lie above).
    assert!(check.energy <= r.objective + 1e-6 * r.objective.abs());
    (r, check.energy)
}

/// A movement's energy `a/d + b + c d` on `[lo, hi]`.
#[derive(Clone, Copy)]
struct Move {
    a: f64,
    b: f64,
    c: f64,
    lo: f64,
    hi: f64,
}

impl Move {
    fn e(&self, d: f64) -> f64 {
        self.a / d + self.b + self.c * d
    }
    /// argmin of `E(d) + mu d` on `[lo, hi]` (closed form of the stationary point).
    fn best(&self, mu: f64) -> f64 {
        let k = self.c + mu;
        if k <= 0.0 {
            self.hi
        } else {
            (self.a / k).sqrt().clamp(self.lo, self.hi)
        }
    }
}

/// The least `Σ E_i(d_i) + p w` with `Σ d_i + w = budget`, `w ∈ [wlo, whi]`: KKT with the
/// multiplier `mu − p` of the budget, found by bisection (`Σ d_i(mu)` decreases in `mu`).
/// `None` when infeasible.
fn allocate(moves: &[Move], p: f64, budget: f64, wlo: f64, whi: f64) -> Option<f64> {
    let (smin, smax) = (budget - whi, budget - wlo);
    let lo_sum: f64 = moves.iter().map(|m| m.lo).sum();
    let hi_sum: f64 = moves.iter().map(|m| m.hi).sum();
    if lo_sum > smax + 1e-12 || hi_sum < smin - 1e-12 {
        return None;
    }
    let total = |mu: f64| moves.iter().map(|m| m.best(mu)).sum::<f64>();
    // Unconstrained in the budget: each d_i minimises E_i(d) − p d.
    let mut mu = -p;
    let s = total(mu);
    if s > smax || s < smin {
        let target = if s > smax { smax } else { smin };
        let (mut a, mut b) = (-1e7, 1e7);
        for _ in 0..200 {
            let m = 0.5 * (a + b);
            if total(m) > target { a = m } else { b = m }
        }
        mu = 0.5 * (a + b);
    }
    let ds: Vec<f64> = moves.iter().map(|m| m.best(mu)).collect();
    let w = budget - ds.iter().sum::<f64>();
    Some(moves.iter().zip(&ds).map(|(m, &d)| m.e(d)).sum::<f64>() + p * w.clamp(wlo, whi))
}

#[test]
fn locations_and_power_modes_match_enumeration() {
    let cell = cell_of("modes-locations.xml", fixture("modes-locations.xml"));
    let (r, energy) = solved(&cell, &tight());
    // The fixture: wait at location 0 (420 W motors, 90 W brakes from 3 s) or 1 (400 / 80 W),
    // then the movement from there to the 2-s work (900 W) and back; period 10 s.
    let into = [
        Move {
            a: 300.0,
            b: 20.0,
            c: 150.0,
            lo: 1.0,
            hi: 6.0,
        },
        Move {
            a: 60.0,
            b: 10.0,
            c: 150.0,
            lo: 1.5,
            hi: 6.0,
        },
    ];
    let back = [
        Move {
            a: 250.0,
            b: 5.0,
            c: 150.0,
            lo: 1.0,
            hi: 6.0,
        },
        Move {
            a: 80.0,
            b: 0.0,
            c: 150.0,
            lo: 1.0,
            hi: 5.0,
        },
    ];
    let power = [[420.0, 90.0], [400.0, 80.0]];
    let min_idle = [0.0, 3.0];
    let mut all = Vec::new();
    for loc in 0..2 {
        for mode in 0..2 {
            let e = allocate(
                &[into[loc], back[loc]],
                power[loc][mode],
                8.0,
                min_idle[mode],
                20.0,
            );
            if let Some(e) = e {
                all.push((e + 900.0 * 2.0, loc, mode));
            }
        }
    }
    all.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (best, loc, mode) = all[0];
    assert!(
        (energy - best).abs() <= 1e-4 * best,
        "MILP {energy} vs enumeration {all:?}"
    );
    assert!(
        all[1].0 - best > 1.0,
        "the fixture should make the choice matter: {all:?}"
    );
    let s = r.schedule.expect("schedule");
    assert_eq!(
        (s.statics[0][0].location, s.statics[0][0].mode),
        (loc, mode),
        "{all:?}"
    );
    // The brakes win, with the wait cut to their minimal time or beyond.
    assert_eq!(mode, 1, "{all:?}");
    assert!(s.statics[0][0].duration >= 3.0 - 1e-6);
}

#[test]
fn order_of_activities_matches_enumeration() {
    let cell = cell_of("order.xml", fixture("order.xml"));
    let (r, energy) = solved(&cell, &tight());
    let m = |a, c| Move {
        a,
        b: 0.0,
        c,
        lo: 0.5,
        hi: 5.0,
    };
    // 0→1→2→0 or 0→2→1→0; the two 1-s works at 200 W, the wait at 100 W, period 8 s.
    let forward = [
        m(100.0, 60.0),
        Move {
            b: 4.0,
            ..m(90.0, 70.0)
        },
        m(110.0, 65.0),
    ];
    let backward = [m(180.0, 60.0), m(60.0, 70.0), m(120.0, 55.0)];
    let orders = [forward, backward].map(|mv| allocate(&mv, 100.0, 6.0, 0.0, 30.0));
    let best = orders
        .iter()
        .flatten()
        .fold(f64::INFINITY, |a, &b| a.min(b))
        + 400.0;
    assert!(
        (energy - best).abs() <= 1e-4 * best,
        "MILP {energy} vs enumeration {best}"
    );
    let (f, b) = (
        orders[0].expect("feasible") + 400.0,
        orders[1].expect("feasible") + 400.0,
    );
    assert!(
        (f - b).abs() > 1.0,
        "the fixture should make the order matter: {f} vs {b}"
    );
    // The schedule takes the cheaper order: activity 10 (0→1) is performed iff forward wins.
    let s = r.schedule.expect("schedule");
    assert_eq!(s.dynamics[0][0].movement.is_some(), f < b);
}

/// The collision fixture with the two lags set to `lag` (b's work starts `lag` after a's).
fn collision_cell(lag: f64, compatible: bool) -> CyclicCell {
    let mut text = fixture("collision.xml")
        .replace("<length>9</length>", "<length>LAG</length>")
        .replace("<length>-9</length>", "<length>-LAG</length>")
        .replace("-LAG", &format!("{}", -lag))
        .replace("LAG", &format!("{lag}"));
    if compatible {
        text = text.replace(
            "</time-compatibility>",
            "</time-compatibility><spatial-compatibility><compatible-pair>\
             <location aid=\"1\" lid=\"1\" /><location aid=\"5\" lid=\"0\" />\
             </compatible-pair></spatial-compatibility>",
        );
    }
    cell_of("collision.xml", text)
}

#[test]
fn collisions_modulo_the_period_match_enumeration() {
    // a's work [x, x+3] at location 0 meets b's [x+lag, x+lag+3] when, for some whole k, the
    // intervals [0, 3] and [lag + 10k, lag + 10k + 3] overlap.
    let meets = |lag: f64| {
        (-3..=3).any(|k| {
            let s = lag + 10.0 * f64::from(k);
            3.0f64.min(s + 3.0) - 0.0f64.max(s) > 1e-9
        })
    };
    // Energies: each robot waits 5 s at 50 W; b works at 100 W (+20 J moves): 570 J; a at
    // location 0: 570 J, at location 1: 50·5 + 300·3 + 24 = 1174 J.
    let mut seen = [false; 2];
    for lag in [
        -9.0, -7.0, -3.0, -2.5, 0.0, 2.0, 3.0, 5.0, 6.5, 7.0, 8.0, 9.0,
    ] {
        let cell = collision_cell(lag, false);
        let (r, energy) = solved(&cell, &tight());
        let free = !meets(lag);
        seen[usize::from(free)] = true;
        let best = 570.0 + if free { 570.0 } else { 1174.0 };
        assert!(
            (energy - best).abs() < 1e-6,
            "lag {lag}: MILP {energy} vs {best}"
        );
        let loc = r.schedule.expect("schedule").statics[0][1].location;
        assert_eq!(loc, usize::from(!free), "lag {lag}");
    }
    assert!(seen[0] && seen[1]);
    // 9 s apart in a 10-s period, [0, 3] and [9, 12] are disjoint: they meet only across the
    // cycle boundary.
    assert!(meets(9.0));
}

#[test]
fn spatial_compatibility_forces_the_partner_location() {
    // b's only work location is compatible only with a's location 1: a must take it even when
    // nothing collides (lag 5 s).
    let (_, free) = solved(&collision_cell(5.0, false), &tight());
    let (r, tied) = solved(&collision_cell(5.0, true), &tight());
    assert!((free - 1140.0).abs() < 1e-6, "{free}");
    assert!((tied - 1744.0).abs() < 1e-6, "{tied}");
    assert_eq!(r.schedule.expect("schedule").statics[0][1].location, 1);
}

#[test]
fn checker_rejects_a_broken_schedule() {
    let cell = collision_cell(9.0, false);
    let r = cellc::solve_cyclic(&cell, &tight()).expect("solves");
    let mut s = r.schedule.expect("schedule");
    // Back to the colliding location, with its movements: the collision across the period.
    s.statics[0][1].location = 0;
    s.dynamics[0][0].movement = Some(0);
    s.dynamics[0][1].movement = Some(0);
    let c = cellc::check_cyclic(&cell, &s);
    assert!(
        c.violations.iter().any(|v| v.contains("collision")),
        "{:?}",
        c.violations
    );
    // A shifted start breaks the robot's cycle.
    let mut s2 = cellc::solve_cyclic(&cell, &tight())
        .expect("solves")
        .schedule
        .expect("schedule");
    s2.statics[1][1].start += 0.5;
    let c2 = cellc::check_cyclic(&cell, &s2);
    assert!(
        c2.violations.iter().any(|v| v.contains("off the end")),
        "{:?}",
        c2.violations
    );
    assert!(
        c2.violations.iter().any(|v| v.contains("time lag")),
        "{:?}",
        c2.violations
    );
}

fn datasets() -> Option<PathBuf> {
    let d = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/datasets");
    if d.join("dataset.xsd").exists() {
        Some(d)
    } else {
        println!("note: ../shared/datasets is absent; the Škoda checks are skipped");
        None
    }
}

fn skoda(dir: &Path, which: &str) -> CyclicCell {
    let name = format!("SkodaRoboticCell-{which}.xml");
    let text = std::fs::read_to_string(dir.join(&name)).expect("readable");
    cell_of(&name, text)
}

fn segments(n: usize) -> CyclicOptions {
    CyclicOptions {
        segments: Some(n),
        ..CyclicOptions::default()
    }
}

#[test]
fn skoda_motors_only_matches_the_published_optimum() {
    let Some(dir) = datasets() else { return };
    let cell = skoda(&dir, "MotorsOnly");
    assert_eq!((cell.robots.len(), cell.lags.len()), (6, 9));
    // The published tool's linearisation (10 segments): its proven optimum, 400971.38 J.
    let (r, _) = solved(&cell, &segments(10));
    assert!((r.objective - 400971.38).abs() < 0.01, "{}", r.objective);
    // Finer PWLs only lower the true optimum.
    let (_, fine) = solved(&cell, &CyclicOptions::default());
    assert!(fine < 400971.38 && fine > 400971.38 * 0.998, "{fine}");
}

#[test]
fn skoda_power_saving_modes_match_the_published_figures() {
    let Some(dir) = datasets() else { return };
    let cell = skoda(&dir, "PowerSavingModes");
    // 10 segments: 391252.46 J on the linearisation, 391047.96 J true; 50 segments: 390674.77 J
    // true (the figures of the published tool).
    let (r, true10) = solved(&cell, &segments(10));
    assert!((r.objective - 391252.46).abs() < 0.01, "{}", r.objective);
    assert!((true10 - 391047.96).abs() < 0.01, "{true10}");
    let (_, true50) = solved(&cell, &segments(50));
    assert!((true50 - 390674.77).abs() < 0.5, "{true50}");
    // The default tolerance meets the target (≤ 390675 J true).
    let (_, fine) = solved(&cell, &CyclicOptions::default());
    assert!(fine <= 390675.0, "{fine}");
}

#[test]
fn generated_cell_matches_the_published_proven_optimum() {
    // cells_40act #0: two robots, 40 activities with alternative locations and movements, a
    // choice of order, collisions and hand-over compatibility. The published tool proves
    // 5985.54 J on its 10-segment linearisation; the same linearisation here must reach it,
    // and the bound must not pass it.
    let Some(dir) = datasets() else { return };
    let text = std::fs::read_to_string(dir.join("cells_40act.xml")).expect("readable");
    let cell = cell_of("cells_40act.xml", text);
    assert_eq!(cell.robots.len(), 2);
    let mut opts = segments(10);
    opts.solver.gap = 1e-6;
    let (r, energy) = solved(&cell, &opts);
    assert!((r.objective - 5985.54).abs() < 0.01, "{}", r.objective);
    assert!(r.bound <= 5985.54 + 0.01, "{}", r.bound);
    assert!(energy < r.objective);
}
