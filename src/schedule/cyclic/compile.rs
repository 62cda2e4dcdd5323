//! A [`CyclicCell`] → its MILP (equations C1–C9 of `docs/scheduling.md`, "Cyclic cells").

use crate::milp::{ColId, Expr, Origin, Problem, VarKind};
use crate::model::MAX_CYCLE;
use crate::model::PwlTolerance;
use crate::model::cyclic::{ActRef, CyclicCell, ModeRef};
use crate::schedule::pwl;

use super::{CyclicError, CyclicSchedule, DynamicChoice, StaticChoice};

/// One (location, mode) alternative of a static activity: its selector and its duration share.
#[derive(Debug, Clone, Copy)]
pub struct LocMode {
    /// Location index.
    pub loc: usize,
    /// Mode index.
    pub mode: usize,
    /// Selector `u` (binary, or fixed at 1 for the only alternative).
    pub select: ColId,
    /// Duration spent in this alternative `t` (0 unless selected).
    pub dur: ColId,
}

/// One movement alternative of a dynamic activity.
#[derive(Debug, Clone, Copy)]
pub struct MoveAlt {
    /// Movement index.
    pub mov: usize,
    /// Selector `y`.
    pub select: ColId,
    /// Duration of this movement (0 unless selected).
    pub dur: ColId,
    /// Its PWL energy `W` (`None`: a single-point PWL, a constant on the selector).
    pub energy: Option<ColId>,
}

/// Columns of one activity.
#[derive(Debug, Clone)]
pub struct ActCols<A> {
    /// Start `s`.
    pub start: ColId,
    /// Duration `d`.
    pub dur: ColId,
    /// Alternatives.
    pub alts: Vec<A>,
}

impl ActCols<LocMode> {
    /// The alternative chosen at column values `x`: the one with the largest selector.
    pub fn chosen(&self, x: &[f64]) -> Option<&LocMode> {
        let v = |c: ColId| x.get(c.0).copied().unwrap_or(0.0);
        self.alts
            .iter()
            .max_by(|p, q| v(p.select).total_cmp(&v(q.select)))
    }
}

/// The compiled MILP and where its columns are.
#[derive(Debug, Clone)]
pub struct CyclicCompiled {
    /// The MILP.
    pub problem: Problem,
    /// `statics[r][i]`.
    pub statics: Vec<Vec<ActCols<LocMode>>>,
    /// `dynamics[r][i]`.
    pub dynamics: Vec<Vec<ActCols<MoveAlt>>>,
    /// Worst relative PWL error of any movement.
    pub pwl_error: f64,
}

impl CyclicCompiled {
    /// The robot each column belongs to (`None`: a collision's period shift, which couples two
    /// robots). Every objective term belongs to one robot.
    pub fn owners(&self) -> Vec<Option<usize>> {
        let mut owner = vec![None; self.problem.columns.len()];
        let mut own = |c: ColId, r: usize| {
            if let Some(o) = owner.get_mut(c.0) {
                *o = Some(r);
            }
        };
        for (r, acts) in self.statics.iter().enumerate() {
            for a in acts {
                let alts = a.alts.iter().flat_map(|x| [x.select, x.dur]);
                [a.start, a.dur]
                    .into_iter()
                    .chain(alts)
                    .for_each(|c| own(c, r));
            }
        }
        for (r, acts) in self.dynamics.iter().enumerate() {
            for a in acts {
                let alts = a
                    .alts
                    .iter()
                    .flat_map(|x| [Some(x.select), Some(x.dur), x.energy]);
                let cols = [a.start, a.dur].into_iter().chain(alts.flatten());
                cols.for_each(|c| own(c, r));
            }
        }
        owner
    }

    /// The schedule at column values `x`.
    pub fn schedule(&self, x: &[f64]) -> CyclicSchedule {
        let v = |c: ColId| x.get(c.0).copied().unwrap_or(0.0);
        let statics = self
            .statics
            .iter()
            .map(|acts| {
                acts.iter()
                    .map(|a| {
                        let best = a.chosen(x);
                        StaticChoice {
                            start: v(a.start),
                            duration: v(a.dur),
                            location: best.map_or(0, |b| b.loc),
                            mode: best.map_or(0, |b| b.mode),
                        }
                    })
                    .collect()
            })
            .collect();
        let dynamics = self
            .dynamics
            .iter()
            .map(|acts| {
                acts.iter()
                    .map(|a| DynamicChoice {
                        start: v(a.start),
                        duration: v(a.dur),
                        movement: a.alts.iter().find(|m| v(m.select) > 0.5).map(|m| m.mov),
                    })
                    .collect()
            })
            .collect();
        CyclicSchedule { statics, dynamics }
    }
}

/// How movements' energy functions become piecewise linear.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pwl {
    /// Adaptive breakpoints to a tolerance (`pwl::approximate`).
    Tolerance(PwlTolerance),
    /// This many segments of equal length.
    Segments(usize),
}

impl From<&super::CyclicOptions> for Pwl {
    fn from(o: &super::CyclicOptions) -> Pwl {
        o.segments
            .map_or(Pwl::Tolerance(o.tolerance), Pwl::Segments)
    }
}

impl Pwl {
    /// The PWL of `mv`'s energy function.
    fn of(self, mv: &crate::model::cyclic::Movement) -> pwl::Pwl {
        let f = crate::model::EnergyFunction::Polynomial {
            terms: mv.energy.clone(),
            min: mv.min,
            max: mv.max,
        };
        let samples = pwl::samples(&crate::schedule::OpEnergy::Given(f), mv.min, mv.max);
        match self {
            Pwl::Tolerance(tol) => pwl::approximate(&samples, tol),
            Pwl::Segments(n) => {
                let points = curvature_breakpoints(mv, n.max(1));
                let mut p = pwl::Pwl {
                    convex: pwl::is_convex(&points),
                    points,
                    max_error: 0.0,
                    max_rel_error: 0.0,
                };
                for &(d, e) in &samples {
                    let err = (p.eval(d) - e).abs();
                    p.max_error = p.max_error.max(err);
                    p.max_rel_error = p.max_rel_error.max(err / e.abs().max(1e-12));
                }
                p
            }
        }
    }
}

/// About `n` segments placed as the published tool places them (Bukata et al.): on a grid of
/// `10 n` steps, each interior sample weighs its curvature `|E''|` (second difference) plus the
/// mean curvature; a breakpoint is placed each time the accumulated weight reaches `1/n` of the
/// total, so segments are short where the function bends and never longer than about `2/n` of
/// the domain. The ends are always breakpoints.
fn curvature_breakpoints(mv: &crate::model::cyclic::Movement, n: usize) -> Vec<(f64, f64)> {
    let (lo, hi) = (mv.min, mv.max);
    if hi <= lo {
        return vec![(lo, mv.energy_at(lo))];
    }
    let steps = 10 * n;
    let h = (hi - lo) / steps as f64;
    let at = |k: usize| lo + h * k as f64;
    let weights: Vec<(f64, f64)> = (1..steps)
        .map(|k| {
            let curv =
                mv.energy_at(at(k - 1)) - 2.0 * mv.energy_at(at(k)) + mv.energy_at(at(k + 1));
            (at(k), curv.abs() / (h * h))
        })
        .collect();
    let total: f64 = weights.iter().map(|w| w.1).sum();
    let mean = total / weights.len().max(1) as f64;
    let quantum = 2.0 * total / n as f64;
    let mut points = vec![(lo, mv.energy_at(lo))];
    let mut acc = 0.0;
    for &(d, w) in &weights {
        if acc >= quantum && quantum > 0.0 {
            points.push((d, mv.energy_at(d)));
            acc -= quantum;
        }
        acc += w + mean;
    }
    points.push((hi, mv.energy_at(hi)));
    points
}

/// The bound `H` on every start: robot 0's cycle is `[0, C]`, and every other robot's is taken
/// to lie within `|R| C` plus what all the time lags together can demand (`Σ |l| + |h| C`) of it.
/// An assumption (docs/scheduling.md, C4): a cell needing its cycles further apart would be
/// reported infeasible.
fn horizon(cell: &CyclicCell) -> f64 {
    let c = cell.cycle;
    let lags: f64 = cell
        .lags
        .iter()
        .map(|l| l.length.abs() + f64::from(l.height.unsigned_abs()) * c)
        .sum();
    cell.robots.len() as f64 * c + lags
}

/// `cell` with every longest duration beyond [`MAX_CYCLE`] cut to the period: no activity
/// outlasts its cycle, so the schedules are the same, but the MILP's bounds (and the PWL
/// ranges) stay finite. A dataset's `max-duration` of 1e20 s otherwise made HiGHS end in an
/// error. Shorter ones are kept as written: the PWL of `--segments N` spreads its segments
/// over the range as written, as the published tool's does.
fn within_period(cell: &CyclicCell) -> std::borrow::Cow<'_, CyclicCell> {
    let c = cell.cycle;
    let long = cell.robots.iter().any(|r| {
        r.statics.iter().any(|s| s.max > MAX_CYCLE)
            || (r.dynamics.iter()).any(|d| d.movements.iter().any(|m| m.max > MAX_CYCLE))
    });
    if !long {
        return std::borrow::Cow::Borrowed(cell);
    }
    let mut cut = cell.clone();
    for r in &mut cut.robots {
        for s in r.statics.iter_mut().filter(|s| s.max > MAX_CYCLE) {
            s.max = c.max(s.min);
        }
        let movements = r.dynamics.iter_mut().flat_map(|d| d.movements.iter_mut());
        for m in movements.filter(|m| m.max > MAX_CYCLE) {
            m.max = c.max(m.min);
        }
    }
    std::borrow::Cow::Owned(cut)
}

/// Compiles `cell` with movement PWLs made as `tol` says.
pub fn compile(cell: &CyclicCell, tol: Pwl) -> Result<CyclicCompiled, CyclicError> {
    let cell = &*within_period(cell);
    let mut b = Builder {
        cell,
        p: Problem::new(cell.name.clone()),
        horizon: horizon(cell),
        statics: Vec::new(),
        dynamics: Vec::new(),
        pwl_error: 0.0,
    };
    b.static_activities()?;
    b.dynamic_activities(tol)?;
    b.flow();
    b.precedences();
    b.time_lags();
    b.compatibility();
    b.collisions();
    Ok(CyclicCompiled {
        problem: b.p,
        statics: b.statics,
        dynamics: b.dynamics,
        pwl_error: b.pwl_error,
    })
}

struct Builder<'a> {
    cell: &'a CyclicCell,
    p: Problem,
    /// Every start lies in `[-horizon, horizon]`; robot 0's cycle is `[0, C]`.
    horizon: f64,
    statics: Vec<Vec<ActCols<LocMode>>>,
    dynamics: Vec<Vec<ActCols<MoveAlt>>>,
    pwl_error: f64,
}

impl Builder<'_> {
    fn origin(&self, construct: &'static str, a: ActRef) -> Origin {
        let span = match a {
            ActRef::Static(r, i) => self.cell.robots[r].statics[i].span,
            ActRef::Dynamic(r, i) => self.cell.robots[r].dynamics[i].span,
        };
        Origin::new(construct, self.cell.label(a), span)
    }

    /// A selector: binary, or a column fixed at 1 when it is the only alternative.
    fn selector(&mut self, name: String, only: bool, o: Origin) -> ColId {
        if only {
            self.p.add_column(name, VarKind::Continuous, 1.0, 1.0, o)
        } else {
            self.p.add_column(name, VarKind::Binary, 0.0, 1.0, o)
        }
    }

    /// The start `s[label]` in `[-H, H]` and duration `d[label]` in `[lo, hi]` of an activity.
    fn timing(&mut self, label: &str, (lo, hi): (f64, f64), o: &Origin) -> (ColId, ColId) {
        let h = self.horizon;
        let s = self
            .p
            .add_column(format!("s[{label}]"), VarKind::Continuous, -h, h, o.clone());
        let d = self.p.add_column(
            format!("d[{label}]"),
            VarKind::Continuous,
            lo,
            hi,
            o.clone(),
        );
        (s, d)
    }

    /// One alternative: its selector `sel` and the duration `dur` it carries,
    /// `lo sel ≤ dur ≤ hi sel` (rows `{dur}_lo`, `{dur}_hi`).
    fn alternative(
        &mut self,
        (sel, dur): (&str, &str),
        tag: &str,
        (lo, hi): (f64, f64),
        only: bool,
        o: &Origin,
    ) -> (ColId, ColId) {
        let u = self.selector(format!("{sel}[{tag}]"), only, o.clone());
        let t = self.p.add_column(
            format!("{dur}[{tag}]"),
            VarKind::Continuous,
            0.0,
            hi,
            o.clone(),
        );
        self.p
            .add_constraint(format!("{dur}_lo[{tag}]"), (t - lo * u).geq(0.0), o.clone());
        self.p
            .add_constraint(format!("{dur}_hi[{tag}]"), (t - hi * u).leq(0.0), o.clone());
        (u, t)
    }

    /// C1: a static activity's (location, mode) pairs in their convex hull:
    /// `Σ u = 1`, `d = Σ t`, `max(min, idle_m) u ≤ t ≤ max u`; energy `Σ P_lm t`.
    fn static_activities(&mut self) -> Result<(), CyclicError> {
        for (r, robot) in self.cell.robots.iter().enumerate() {
            let mut acts = Vec::new();
            for (i, s) in robot.statics.iter().enumerate() {
                let a = ActRef::Static(r, i);
                let label = self.cell.label(a);
                let o = self.origin("static", a);
                let pairs: Vec<(usize, usize, f64, f64)> = s
                    .locations
                    .iter()
                    .enumerate()
                    .flat_map(|(l, loc)| {
                        robot.modes.iter().enumerate().filter_map(move |(m, mode)| {
                            let lo = s.min.max(mode.min_idle);
                            let p = loc.power[m]?;
                            (lo <= s.max).then_some((l, m, p, lo))
                        })
                    })
                    .collect();
                if pairs.is_empty() {
                    return Err(CyclicError::NoMode {
                        label,
                        span: s.span,
                    });
                }
                let (start, dur) = self.timing(&label, (s.min, s.max), &o);
                let only = pairs.len() == 1;
                let mut alts = Vec::new();
                for &(l, m, power, lo) in &pairs {
                    let tag = format!("{label}@l{}:{}", s.locations[l].id, robot.modes[m].id);
                    let (u, t) = self.alternative(("u", "t"), &tag, (lo, s.max), only, &o);
                    self.p.add_objective(t, power);
                    alts.push(LocMode {
                        loc: l,
                        mode: m,
                        select: u,
                        dur: t,
                    });
                }
                let one: Expr = alts
                    .iter()
                    .map(|x| Expr::from(x.select))
                    .fold(Expr::constant(0.0), |a, e| a + e);
                self.p
                    .add_constraint(format!("one[{label}]"), one.equals(1.0), o.clone());
                let parts = alts.iter().fold(Expr::from(dur), |acc, x| acc - x.dur);
                self.p
                    .add_constraint(format!("dsum[{label}]"), parts.equals(0.0), o);
                acts.push(ActCols { start, dur, alts });
            }
            self.statics.push(acts);
        }
        Ok(())
    }

    /// True when `robots[r].dynamics[e]` is the only way out of its static activity: then it is
    /// always performed.
    fn mandatory(&self, r: usize, e: usize) -> bool {
        let robot = &self.cell.robots[r];
        let from = robot.dynamics[e].from;
        robot.dynamics.iter().filter(|d| d.from == from).count() == 1
    }

    /// C2: a dynamic activity's movements: `min_t y ≤ d_t ≤ max_t y`, `d = Σ d_t`, and the PWL
    /// chords in perspective form `W_t ≥ a_k y + b_k d_t` (so `W_t ≥ 0` when not chosen).
    fn dynamic_activities(&mut self, tol: Pwl) -> Result<(), CyclicError> {
        for (r, robot) in self.cell.robots.iter().enumerate() {
            let mut acts = Vec::new();
            for (e, dy) in robot.dynamics.iter().enumerate() {
                let a = ActRef::Dynamic(r, e);
                let label = self.cell.label(a);
                let o = self.origin("dynamic", a);
                let dmax = dy.movements.iter().map(|m| m.max).fold(0.0, f64::max);
                let (start, dur) = self.timing(&label, (0.0, dmax), &o);
                let only = dy.movements.len() == 1 && self.mandatory(r, e);
                let mut alts = Vec::new();
                for (t, mv) in dy.movements.iter().enumerate() {
                    let tag = format!("{label}#m{}", mv.id);
                    let (y, dt) = self.alternative(("y", "dm"), &tag, (mv.min, mv.max), only, &o);
                    let approx = tol.of(mv);
                    if !approx.convex {
                        return Err(CyclicError::NotConvex {
                            label: tag,
                            span: mv.span,
                        });
                    }
                    self.pwl_error = self.pwl_error.max(approx.max_rel_error);
                    let mut energy = None;
                    if approx.points.len() == 1 {
                        self.p.add_objective(y, approx.points[0].1);
                    } else {
                        let w = self.p.add_column(
                            format!("W[{tag}]"),
                            VarKind::Continuous,
                            f64::NEG_INFINITY,
                            f64::INFINITY,
                            o.clone(),
                        );
                        for (k, (ak, bk)) in approx.lines().into_iter().enumerate() {
                            self.p.add_constraint(
                                format!("pwl[{tag}#{k}]"),
                                (w - ak * y - bk * dt).geq(0.0),
                                o.clone(),
                            );
                        }
                        self.p.add_objective(w, 1.0);
                        energy = Some(w);
                    }
                    alts.push(MoveAlt {
                        mov: t,
                        select: y,
                        dur: dt,
                        energy,
                    });
                }
                let parts = alts.iter().fold(Expr::from(dur), |acc, x| acc - x.dur);
                self.p
                    .add_constraint(format!("dsum[{label}]"), parts.equals(0.0), o);
                acts.push(ActCols { start, dur, alts });
            }
            self.dynamics.push(acts);
        }
        Ok(())
    }

    /// `x_il`: the selector sum of location `l` of static activity `i` of robot `r`.
    fn located(&self, r: usize, i: usize, l: usize) -> Expr {
        self.statics[r][i]
            .alts
            .iter()
            .filter(|a| a.loc == l)
            .fold(Expr::constant(0.0), |acc, a| acc + a.select)
    }

    /// `w_e = Σ_t y_t`: whether dynamic activity `e` is performed.
    fn performed(&self, r: usize, e: usize) -> Expr {
        self.dynamics[r][e]
            .alts
            .iter()
            .fold(Expr::constant(0.0), |acc, a| acc + a.select)
    }

    /// C3: the robot enters and leaves each chosen location once, by movements from and to it.
    fn flow(&mut self) {
        for (r, robot) in self.cell.robots.iter().enumerate() {
            for (i, s) in robot.statics.iter().enumerate() {
                for (l, loc) in s.locations.iter().enumerate() {
                    let (mut into, mut out) = (Expr::constant(0.0), Expr::constant(0.0));
                    for (e, d) in robot.dynamics.iter().enumerate() {
                        for alt in &self.dynamics[r][e].alts {
                            let mv = &d.movements[alt.mov];
                            if d.to == i && mv.to_loc == l {
                                into = into + alt.select;
                            }
                            if d.from == i && mv.from_loc == l {
                                out = out + alt.select;
                            }
                        }
                    }
                    let x = self.located(r, i, l);
                    let o = Origin::new(
                        "location",
                        self.cell.mode_label(ModeRef::Location {
                            robot: r,
                            act: i,
                            loc: l,
                        }),
                        loc.span,
                    );
                    let tag = self.cell.mode_label(ModeRef::Location {
                        robot: r,
                        act: i,
                        loc: l,
                    });
                    self.p.add_constraint(
                        format!("in[{tag}]"),
                        (into - x.clone()).equals(0.0),
                        o.clone(),
                    );
                    self.p
                        .add_constraint(format!("out[{tag}]"), (out - x).equals(0.0), o);
                }
            }
        }
    }

    /// C4: the cycle of each robot: a dynamic activity starts when its static activity ends
    /// (`C` earlier after the last one); a static activity starts when the performed dynamic
    /// activity into it ends (`|s_j − s_e − d_e| ≤ C (1 − w_e)` when it may not be performed).
    fn precedences(&mut self) {
        let c = self.cell.cycle;
        // Valid and tight: the performed activities of a robot fill its period exactly (an
        // activity not performed has duration 0). Implied by the chaining when every `w` is
        // whole, not in the LP relaxation, where `enter_lo`/`enter_hi` loosen with `w`.
        for (r, robot) in self.cell.robots.iter().enumerate() {
            let total = self.statics[r]
                .iter()
                .map(|a| a.dur)
                .chain(self.dynamics[r].iter().map(|a| a.dur))
                .fold(Expr::constant(0.0), |acc, d| acc + d);
            let o = Origin::new("robot", robot.name.clone(), robot.span);
            self.p
                .add_constraint(format!("period[{}]", robot.name), total.equals(c), o);
        }
        // Shifting every start by one constant changes nothing: robot 0's cycle ends at C.
        if let Some(robot) = self.cell.robots.first() {
            let last = &self.statics[0][robot.last];
            let (s, d) = (last.start, last.dur);
            let o = self.origin("robot", ActRef::Static(0, robot.last));
            self.p.add_constraint("anchor", (s + d).equals(c), o);
        }
        for (r, robot) in self.cell.robots.iter().enumerate() {
            for (e, d) in robot.dynamics.iter().enumerate() {
                let (de, se) = (&self.dynamics[r][e], &self.statics[r][d.from]);
                let (s_e, d_e) = (de.start, de.dur);
                let (s_i, d_i) = (se.start, se.dur);
                let s_j = self.statics[r][d.to].start;
                let label = self.cell.label(ActRef::Dynamic(r, e));
                let o = self.origin("dynamic", ActRef::Dynamic(r, e));
                let wrap = if d.from == robot.last { -c } else { 0.0 };
                self.p.add_constraint(
                    format!("leave[{label}]"),
                    (s_e - s_i - d_i).equals(wrap),
                    o.clone(),
                );
                let gap = Expr::from(s_j) - s_e - d_e;
                if self.mandatory(r, e) {
                    self.p
                        .add_constraint(format!("enter[{label}]"), gap.equals(0.0), o);
                } else {
                    let w = self.performed(r, e);
                    self.p.add_constraint(
                        format!("enter_lo[{label}]"),
                        (gap.clone() - c * w.clone()).geq(-c),
                        o.clone(),
                    );
                    self.p
                        .add_constraint(format!("enter_hi[{label}]"), (gap + c * w).leq(c), o);
                }
            }
        }
    }

    fn start_of(&self, a: ActRef) -> ColId {
        match a {
            ActRef::Static(r, i) => self.statics[r][i].start,
            ActRef::Dynamic(r, i) => self.dynamics[r][i].start,
        }
    }

    fn dur_of(&self, a: ActRef) -> ColId {
        match a {
            ActRef::Static(r, i) => self.statics[r][i].dur,
            ActRef::Dynamic(r, i) => self.dynamics[r][i].dur,
        }
    }

    /// C5: time lags `s_to − s_from ≥ l − h C`.
    fn time_lags(&mut self) {
        for lag in &self.cell.lags {
            let (from, to) = (self.start_of(lag.from), self.start_of(lag.to));
            let label = format!("{}->{}", self.cell.label(lag.from), self.cell.label(lag.to));
            let o = Origin::new("time-lag", label.clone(), lag.span);
            let rhs = lag.length - f64::from(lag.height) * self.cell.cycle;
            self.p
                .add_constraint(format!("lag[{label}]"), (to - from).geq(rhs), o);
        }
    }

    /// The selector of an alternative: `x_il` of a location, `y_t` of a movement.
    fn chosen(&self, m: ModeRef) -> Expr {
        match m {
            ModeRef::Location { robot, act, loc } => self.located(robot, act, loc),
            ModeRef::Movement { robot, act, mov } => self.dynamics[robot][act]
                .alts
                .iter()
                .find(|a| a.mov == mov)
                .map_or(Expr::constant(0.0), |a| Expr::from(a.select)),
        }
    }

    /// C6: spatial compatibility, per operation: a location of a hand-over is chosen only with
    /// one of the locations compatible with it (`x_p ≤ Σ_{p' ∈ Q_p} x_p'`).
    fn compatibility(&mut self) {
        for (k, pairs) in self.cell.compatibility.iter().enumerate() {
            let mut ends: Vec<ModeRef> = pairs.iter().flat_map(|&(a, b)| [a, b]).collect();
            ends.sort();
            ends.dedup();
            for p in ends {
                let partners = pairs.iter().filter_map(|&(a, b)| {
                    if a == p {
                        Some(b)
                    } else if b == p {
                        Some(a)
                    } else {
                        None
                    }
                });
                let sum = partners.fold(Expr::constant(0.0), |acc, q| acc + self.chosen(q));
                let label = self.cell.mode_label(p);
                let o = Origin::new("spatial-compatibility", label.clone(), self.cell.span);
                self.p.add_constraint(
                    format!("compat[{k}:{label}]"),
                    (self.chosen(p) - sum).leq(0.0),
                    o,
                );
            }
        }
    }

    /// The longest duration of an activity.
    fn dmax(&self, a: ActRef) -> f64 {
        let (lo, hi) = (
            self.p.columns[self.dur_of(a).0].lower,
            self.p.columns[self.dur_of(a).0].upper,
        );
        hi.max(lo)
    }

    /// C7: collisions. Two intervals `[s_a, s_a + d_a]`, `[s_b, s_b + d_b]` repeated with
    /// period `C` are disjoint iff some occurrence `k` of `b` lies in the gap after `a`:
    /// `s_a + d_a ≤ s_b + kC ≤ s_a + C − d_b`, with `k` a general integer (one per collision,
    /// no binaries), relaxed by `M (2 − x_a − x_b)` unless both alternatives are chosen.
    fn collisions(&mut self) {
        let (c, h) = (self.cell.cycle, self.horizon);
        for (n, col) in self.cell.collisions.iter().enumerate() {
            let (a, b) = (col.a.activity(), col.b.activity());
            let (sa, da, sb, db) = (
                self.start_of(a),
                self.dur_of(a),
                self.start_of(b),
                self.dur_of(b),
            );
            let (ma, mb) = (self.dmax(a), self.dmax(b));
            let label = format!(
                "{}|{}",
                self.cell.mode_label(col.a),
                self.cell.mode_label(col.b)
            );
            let o = Origin::new("collision", label.clone(), col.span);
            // Starts lie in [-h, h]: s_b + kC within [s_a, s_a + C] needs |k| C ≤ 2h + C.
            let k_max = ((2.0 * h) / c).ceil() + 1.0;
            let k = self.p.add_column(
                format!("k[{n}:{label}]"),
                VarKind::Integer,
                -k_max,
                k_max,
                o.clone(),
            );
            let both = self.chosen(col.a) + self.chosen(col.b);
            let cols = &self.p.columns;
            let fixed = both
                .terms
                .iter()
                .all(|&(c, _)| cols[c.0].lower == cols[c.0].upper)
                && both.constant
                    + both
                        .terms
                        .iter()
                        .map(|&(c, a)| a * cols[c.0].lower)
                        .sum::<f64>()
                    >= 2.0 - 1e-9;
            // Largest violations of each row over the columns' bounds.
            let m1 = 2.0 * h + ma + k_max * c;
            let m2 = 2.0 * h + mb + k_max * c;
            let relax = |m: f64| {
                if fixed {
                    Expr::constant(0.0)
                } else {
                    m * (2.0 - both.clone())
                }
            };
            let after = Expr::from(sb) + c * k - sa - da + relax(m1);
            self.p
                .add_constraint(format!("col_after[{n}]"), after.geq(0.0), o.clone());
            let before = Expr::from(sa) - sb - c * k - db + relax(m2);
            self.p
                .add_constraint(format!("col_before[{n}]"), before.geq(-c), o);
        }
    }
}
