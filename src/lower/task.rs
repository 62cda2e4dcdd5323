//! Tasks and their operations: motions, holds and given energy functions, zones, durations.

use super::Lower;
use super::error::{
    Counted, Duplicated, Error, Expected, FileKind, JointCountBasis, NameKind, Posed, Warning,
};
use super::robot::check_in_limits;
use super::values::Sink;
use crate::model::{
    self, DurationBounds, EnergyFunction, IdlePower, OpId, OperationKind, Path, RobotId, TaskId,
};
use crate::span::Span;
use crate::syntax::ast;
use crate::units::{Dim, Quantity};

/// Lowers a task and appends its operations; returns its id.
pub(super) fn lower_task(lw: &mut Lower, t: &ast::Task) -> Option<TaskId> {
    let robot_id = lw.robot_id(&t.name.robot)?;
    let robot_name = t.name.robot.name.clone();
    // Names are unique per robot across tasks and operations (both are precedence targets).
    if let Some(first) = name_span(lw, robot_id, &t.name.name.name) {
        lw.sink.error(Error::Duplicate {
            what: Duplicated::Name {
                name: t.name.qualified(),
                robot: robot_name,
            },
            span: t.name.span,
            first,
        });
        return None;
    }
    let task_id = TaskId(lw.tasks.len());
    lw.names.insert(
        (robot_id.0, t.name.name.name.clone()),
        (model::Node::Task(task_id), t.span),
    );
    lw.tasks.push(model::Task {
        name: t.name.name.name.clone(),
        robot: robot_id,
        robot_name: robot_name.clone(),
        ops: Vec::new(),
        span: t.span,
    });
    if t.ops.is_empty() {
        lw.sink.error(Error::EmptyTask {
            task: t.name.qualified(),
            span: t.name.span,
        });
    }
    for op in &t.ops {
        if let Some(first) = name_span(lw, robot_id, &op.name.name) {
            lw.sink.error(Error::Duplicate {
                what: Duplicated::Name {
                    name: format!("{robot_name}.{}", op.name.name),
                    robot: robot_name.clone(),
                },
                span: op.name.span,
                first,
            });
            continue;
        }
        // An invalid operation (already reported) is kept as a placeholder so that
        // precedences naming it do not cascade into "unknown name" errors.
        let o = lower_op(lw, op, robot_id, task_id).unwrap_or_else(|| model::Operation {
            name: op.name.name.clone(),
            robot: robot_id,
            robot_name: robot_name.clone(),
            task: task_id,
            kind: OperationKind::Hold {
                duration: 1.0,
                longest: 1.0,
                power: 0.0,
            },
            zones: Vec::new(),
            duration: DurationBounds::default(),
            idle: None,
            span: op.span,
        });
        let id = OpId(lw.operations.len());
        lw.names.insert(
            (robot_id.0, op.name.name.clone()),
            (model::Node::Op(id), op.span),
        );
        lw.operations.push(o);
        if let Some(task) = lw.tasks.get_mut(task_id.0) {
            task.ops.push(id);
        }
    }
    check_continuity(lw, task_id);
    Some(task_id)
}

/// Warns where a task's motions do not join up: a task starts and ends at the robot's home
/// pose, and each motion through waypoints starts where the previous one ended (a hold stays
/// put; a CSV or given-energy operation leaves the pose unknown here).
fn check_continuity(lw: &mut Lower, task: TaskId) {
    let Some(t) = lw.tasks.get(task.0) else {
        return;
    };
    let Some(robot) = lw.robots.get(t.robot.0) else {
        return;
    };
    let home = robot.home.clone();
    let qualified = t.qualified_name();
    let same = |a: &[f64], b: &[f64]| {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-9)
    };
    let mut at: Option<Vec<f64>> = home.clone();
    let mut after_motion = false;
    let mut warnings = Vec::new();
    let mut last_span = None;
    for id in &t.ops {
        let Some(op) = lw.operations.get(id.0) else {
            continue;
        };
        match &op.kind {
            OperationKind::Move(Path::Waypoints { points, spans }) => {
                if let (Some(cur), Some(first), Some(span)) = (&at, points.first(), spans.first())
                    && !same(cur, first)
                {
                    warnings.push(Warning::MotionStartsElsewhere {
                        op: op.qualified_name(),
                        after_motion,
                        span: *span,
                    });
                }
                at = points.last().cloned();
                after_motion = true;
                last_span = spans.last().copied();
            }
            OperationKind::Hold { .. } => {}
            _ => {
                at = None;
                last_span = None;
            }
        }
    }
    if let (Some(cur), Some(h), Some(span)) = (&at, &home, last_span)
        && !same(cur, h)
    {
        warnings.push(Warning::TaskEndsElsewhere {
            task: qualified,
            span,
        });
    }
    for w in warnings {
        lw.sink.warn(w);
    }
}

fn name_span(lw: &Lower, robot: RobotId, name: &str) -> Option<Span> {
    lw.names.get(&(robot.0, name.to_string())).map(|(_, s)| *s)
}

fn lower_op(
    lw: &mut Lower,
    op: &ast::Operation,
    robot: RobotId,
    task: TaskId,
) -> Option<model::Operation> {
    let before = lw.sink.errors.len();
    let kind = match &op.kind {
        ast::OpKind::Move(ast::PathSpec::Through(v)) => {
            waypoints(lw, robot, v).map(OperationKind::Move)
        }
        ast::OpKind::Move(ast::PathSpec::From { file, time, joints }) => {
            let path = lw.check_readable(file, FileKind::Trajectory);
            let time_scale = scale(lw, time.as_ref(), Quantity::Time);
            let joint_scale = scale(lw, joints.as_ref(), Quantity::JointPosition);
            match (time_scale, joint_scale) {
                (Some(time_scale), Some(joint_scale)) => Some(OperationKind::Move(Path::Samples {
                    written: file.value.clone(),
                    path,
                    time_scale,
                    joint_scale,
                })),
                _ => None,
            }
        }
        ast::OpKind::Hold {
            duration,
            longest,
            power,
        } => {
            let d = lw.sink.scalar(duration, Quantity::Time);
            let d = lw.sink.positive(d, duration.span, "a hold's duration");
            let l = match longest {
                Some(q) => {
                    let l = lw.sink.scalar(q, Quantity::Time);
                    let l = lw.sink.positive(l, q.span, "a hold's longest duration");
                    match (d, l) {
                        (Some(a), Some(b)) if b < a => {
                            lw.sink.error(Error::EmptyDurationRange { span: q.span });
                            None
                        }
                        _ => l,
                    }
                }
                None => d,
            };
            let p = lw.sink.scalar(power, Quantity::Power);
            let p = lw.sink.non_negative(p, power.span, "a hold's power");
            match (d, l, p) {
                (Some(duration), Some(longest), Some(power)) => Some(OperationKind::Hold {
                    duration,
                    longest,
                    power,
                }),
                _ => None,
            }
        }
        ast::OpKind::Given(e) => energy(lw, e).map(OperationKind::Given),
    };
    let mut zones = Vec::new();
    for z in &op.zones {
        if let Some(id) = lw.zone_id(z)
            && !zones.contains(&id)
        {
            zones.push(id);
        }
    }
    let duration = durations(lw, &op.durations);
    let (robot_name, modes): (String, Vec<String>) = match lw.robots.get(robot.0) {
        Some(r) => (
            r.name.clone(),
            r.modes.iter().map(|m| m.name.clone()).collect(),
        ),
        None => (String::new(), Vec::new()),
    };
    let idle = idle_power(lw, &op.idle, &robot_name, &modes);
    if lw.sink.errors.len() > before {
        return None;
    }
    let robot_name = lw
        .robots
        .get(robot.0)
        .map(|r| r.name.clone())
        .unwrap_or_default();
    Some(model::Operation {
        name: op.name.name.clone(),
        robot,
        robot_name,
        task,
        kind: kind?,
        zones,
        duration: duration?,
        idle,
        span: op.span,
    })
}

/// The `idle P (MODE P, …)` clause of an operation or a robot (at most one): powers ≥ 0, modes
/// of the robot (`known`), each once.
pub(super) fn idle_power(
    lw: &mut Lower,
    clauses: &[ast::IdleClause],
    robot_name: &str,
    known: &[String],
) -> Option<IdlePower> {
    let c = clauses.first()?;
    if let Some(second) = clauses.get(1) {
        lw.sink.error(Error::Duplicate {
            what: Duplicated::Idle,
            span: second.span,
            first: c.span,
        });
    }
    let p = lw.sink.scalar(&c.power, Quantity::Power);
    let power = lw.sink.non_negative(p, c.power.span, "an idle power");
    let mut modes: Vec<(usize, f64)> = Vec::new();
    let mut seen: Vec<(usize, Span)> = Vec::new();
    for (name, q) in &c.modes {
        let p = lw.sink.scalar(q, Quantity::Power);
        let p = lw.sink.non_negative(p, q.span, "a mode's idle power");
        let Some(i) = known.iter().position(|k| *k == name.name) else {
            lw.sink.error(Error::UnknownName {
                kind: NameKind::Mode {
                    robot: robot_name.to_string(),
                },
                name: name.name.clone(),
                span: name.span,
                candidates: known.to_vec(),
            });
            continue;
        };
        if let Some(&(_, first)) = seen.iter().find(|(j, _)| *j == i) {
            lw.sink.error(Error::Duplicate {
                what: Duplicated::Mode(name.name.clone()),
                span: name.span,
                first,
            });
            continue;
        }
        seen.push((i, name.span));
        if let Some(p) = p {
            modes.push((i, p));
        }
    }
    Some(IdlePower {
        power: power?,
        modes,
        span: c.span,
    })
}

fn scale(lw: &mut Lower, u: Option<&ast::Unit>, q: Quantity) -> Option<f64> {
    match u {
        Some(u) => lw.sink.unit_of(u, q),
        None => Some(1.0),
    }
}

fn waypoints(lw: &mut Lower, robot: RobotId, v: &ast::Vector) -> Option<Path> {
    let r = lw.robots.get(robot.0).cloned()?;
    let limits = lw.limits.get(robot.0).cloned().flatten();
    let unit = lw.sink.outer_unit(v, None)?;
    if let Some(u) = unit
        && !lw.sink.unit_fits(u, Quantity::JointPosition)
    {
        return None;
    }
    let mut points = Vec::new();
    let mut spans = Vec::new();
    let mut ok = true;
    for item in &v.items {
        match item {
            ast::Value::Home(s) => match &r.home {
                Some(h) => {
                    points.push(h.clone());
                    spans.push(*s);
                }
                None => {
                    lw.sink.error(Error::NoHomePose {
                        robot: r.name.clone(),
                        span: *s,
                        robot_span: r.span,
                    });
                    ok = false;
                }
            },
            ast::Value::Vector(w) => match lw.sink.flat_in(w, unit, Quantity::JointPosition) {
                Some(q) => {
                    // The joint count: known for built-in and DH robots; for a URDF robot,
                    // the length of its home pose, else of the first waypoint.
                    let expected = match (r.dof, &r.home, points.first()) {
                        (Some(n), _, _) => Some((n, JointCountBasis::Robot(r.name.clone()))),
                        (None, Some(h), _) => {
                            Some((h.len(), JointCountBasis::Home(r.name.clone())))
                        }
                        (None, None, Some(p)) => Some((p.len(), JointCountBasis::FirstWaypoint)),
                        (None, None, None) => None,
                    };
                    if let Some((n, basis)) = expected
                        && q.len() != n
                    {
                        lw.sink.error(Error::CountMismatch {
                            what: Counted::Waypoint { expected: n, basis },
                            found: q.len(),
                            span: w.span,
                        });
                        ok = false;
                        continue;
                    }
                    if !check_in_limits(lw, &r, limits.as_deref(), &q, w.span, Posed::Waypoint) {
                        ok = false;
                    }
                    points.push(q);
                    spans.push(w.span);
                }
                None => ok = false,
            },
            ast::Value::Quantity(q) => {
                lw.sink.error(Error::Expected {
                    expected: Expected::Waypoint,
                    span: q.span,
                });
                ok = false;
            }
        }
    }
    if ok && points.len() < 2 {
        lw.sink.error(Error::CountMismatch {
            what: Counted::Waypoints,
            found: points.len(),
            span: v.span,
        });
        ok = false;
    }
    ok.then_some(Path::Waypoints { points, spans })
}

fn energy(lw: &mut Lower, e: &ast::EnergySpec) -> Option<EnergyFunction> {
    match e {
        ast::EnergySpec::Table(points, span) => {
            let mut pts = Vec::new();
            let mut ok = true;
            for (d, en) in points {
                let dv = lw.sink.scalar(d, Quantity::Time);
                let dv = lw.sink.positive(dv, d.span, "a duration");
                let ev = lw.sink.scalar(en, Quantity::Energy);
                let ev = lw.sink.non_negative(ev, en.span, "a given energy");
                match (dv, ev) {
                    (Some(dv), Some(ev)) => {
                        if let Some(&(prev, _)) = pts.last()
                            && dv <= prev
                        {
                            lw.sink.error(Error::TableNotIncreasing { span: d.span });
                            ok = false;
                        }
                        pts.push((dv, ev));
                    }
                    _ => ok = false,
                }
            }
            if points.is_empty() {
                lw.sink.error(Error::EmptyTable { span: *span });
                ok = false;
            }
            ok.then_some(EnergyFunction::Table(pts))
        }
        ast::EnergySpec::Poly {
            terms,
            min,
            max,
            span,
        } => {
            let (mut out, mut ok) = poly_terms(lw.sink, terms);
            let lo = lw.sink.scalar(min, Quantity::Time);
            let lo = lw.sink.positive(lo, min.span, "the shortest duration");
            let hi = lw.sink.scalar(max, Quantity::Time);
            let hi = lw.sink.positive(hi, max.span, "the longest duration");
            let (lo, hi) = (lo?, hi?);
            if lo > hi {
                lw.sink.error(Error::EmptyDurationRange {
                    span: min.span.join(max.span),
                });
                ok = false;
            }
            out.sort_by_key(|(k, _)| *k);
            let f = EnergyFunction::Polynomial {
                terms: out,
                min: lo,
                max: hi,
            };
            (ok && non_negative_energy(lw, &f, *span)).then_some(f)
        }
    }
}

/// The terms `c_k d^k` of a polynomial energy function, in the order written, and whether all
/// lowered: each exponent in -9..=9 and used once, each coefficient of unit `J*s^-k`.
pub(super) fn poly_terms(sink: &mut Sink, terms: &[ast::PolyTerm]) -> (Vec<(i32, f64)>, bool) {
    let mut out: Vec<(i32, f64)> = Vec::new();
    let mut spans: Vec<Span> = Vec::new();
    let mut ok = true;
    for t in terms {
        let k: i32 = match &t.power {
            None => 0,
            Some((s, _)) if s.is_empty() => 1,
            Some((s, sp)) => match s.parse::<i32>() {
                Ok(k) if (-9..=9).contains(&k) => k,
                _ => {
                    sink.error(Error::ExponentRange { span: *sp });
                    ok = false;
                    continue;
                }
            },
        };
        let Some(c) = coefficient(sink, &t.coeff, k) else {
            ok = false;
            continue;
        };
        let c = if t.negative { -c } else { c };
        if let Some(i) = out.iter().position(|(kk, _)| *kk == k) {
            sink.error(Error::Duplicate {
                what: Duplicated::PolyTerm(k),
                span: t.span,
                first: spans[i],
            });
            ok = false;
            continue;
        }
        out.push((k, c));
        spans.push(t.span);
    }
    (out, ok)
}

/// Points at which a given polynomial energy function is checked to be finite and >= 0.
const ENERGY_CHECK_POINTS: usize = 257;

/// Reports an error unless `f` is finite and non-negative at [`ENERGY_CHECK_POINTS`] durations
/// evenly spread over its domain (both ends included).
fn non_negative_energy(lw: &mut Lower, f: &EnergyFunction, span: Span) -> bool {
    let (lo, hi) = f.domain();
    let worst = (0..ENERGY_CHECK_POINTS)
        .map(|i| f.eval(lo + (hi - lo) * i as f64 / (ENERGY_CHECK_POINTS - 1) as f64))
        .fold(
            f64::INFINITY,
            |w, e| if e.is_nan() || e < w { e } else { w },
        );
    if worst.is_finite() && worst >= 0.0 {
        return true;
    }
    lw.sink.error(Error::Bound {
        what: "a given energy function",
        bound: "finite and >= 0 J on its whole duration range",
        why: "an operation cannot return more energy than it uses; checked at 257 durations \
              from the shortest to the longest",
        value: worst,
        span,
    });
    false
}

/// The coefficient c_k of `c_k d^k`, whose unit must be energy × time^-k (`J*s^-k`).
fn coefficient(sink: &mut Sink, c: &ast::Quantity, k: i32) -> Option<f64> {
    let n = sink.number(&c.number, c.number_span)?;
    let kk = i8::try_from(k).unwrap_or(0);
    let want = Dim([1, 2, -2, 0, 0]).times(Dim::TIME.pow(-kk));
    let Some(u) = &c.unit else {
        sink.error(Error::MissingCoefficientUnit {
            k,
            number: c.number.clone(),
            span: c.span,
        });
        return None;
    };
    let v = sink.unit(u)?;
    if v.dim != want {
        sink.error(Error::WrongCoefficientUnit {
            k,
            unit: u.text.clone(),
            found: v.dim,
            span: u.span,
        });
        return None;
    }
    sink.in_si_coefficient(n * v.factor, c, u)
}

fn durations(lw: &mut Lower, clauses: &[ast::DurationClause]) -> Option<DurationBounds> {
    let mut b = DurationBounds::default();
    let mut ok = true;
    let mut min_span: Option<Span> = None;
    let mut max_span: Option<Span> = None;
    let set = |lw: &mut Lower,
               slot: &mut Option<f64>,
               sp: &mut Option<Span>,
               q: &ast::Quantity,
               shortest: bool|
     -> bool {
        if let Some(first) = *sp {
            lw.sink.error(Error::Duplicate {
                what: Duplicated::DurationBound { shortest },
                span: q.span,
                first,
            });
            return false;
        }
        let v = lw.sink.scalar(q, Quantity::Time);
        match lw.sink.positive(v, q.span, "a duration bound") {
            Some(v) => {
                *slot = Some(v);
                *sp = Some(q.span);
                true
            }
            None => false,
        }
    };
    for c in clauses {
        match c {
            ast::DurationClause::Range(a, z, _) => {
                ok &= set(lw, &mut b.min, &mut min_span, a, true);
                ok &= set(lw, &mut b.max, &mut max_span, z, false);
            }
            ast::DurationClause::AtLeast(a, _) => ok &= set(lw, &mut b.min, &mut min_span, a, true),
            ast::DurationClause::AtMost(z, _) => ok &= set(lw, &mut b.max, &mut max_span, z, false),
        }
    }
    if let (Some(lo), Some(hi), Some(ls), Some(hs)) = (b.min, b.max, min_span, max_span)
        && lo > hi
    {
        lw.sink
            .error(Error::ContradictoryDurations { min: ls, max: hs });
        ok = false;
    }
    ok.then_some(b)
}
