//! Robots: model source, drives, friction, limits, payload, home pose, gravity, power modes.

use super::error::{
    Counted, Duplicated, Error, Expected, FileKind, NameKind, Posed, Section, VectorOf,
};
use super::{Lower, block, lit, no_duplicates, strings, unknown_key, value};
use crate::model::{
    self, DhConvention, DhLink, Drives, Friction, JointKind, Limits, Payload, PerJoint, PowerMode,
    RobotSource,
};
use crate::span::Span;
use crate::syntax::ast;
use crate::units::Quantity;

const ROBOT_ITEMS: &[&str] = &[
    "motors",
    "friction",
    "limits",
    "payload",
    "home",
    "gravity",
    "standstill",
    "link",
];

/// Lowers a robot; on errors (reported) the robot is still returned so that its name resolves.
pub(super) fn lower_robot(lw: &mut Lower, r: &ast::Robot) -> model::Robot {
    let (source, dof) = match &r.source {
        ast::RobotSource::Builtin(name) => builtin_source(lw, name),
        ast::RobotSource::Urdf { file, base, tip } => {
            let path = lw.check_readable(file, FileKind::Urdf);
            lw.sink.printable(base);
            lw.sink.printable(tip);
            // Read once here; a failure is reported when the model is built (reading again).
            let text = crate::input::read_to_string(&path)
                .ok()
                .map(std::sync::Arc::from);
            let source = RobotSource::Urdf {
                written: file.value.clone(),
                path,
                base: base.value.clone(),
                tip: tip.value.clone(),
                text,
            };
            (source, None)
        }
        ast::RobotSource::Dh { convention } => dh_source(lw, r, convention),
    };
    let mut robot = model::Robot::new(r.name.name.clone(), source, dof, r.span);
    let home_lit = robot_items(lw, r, &mut robot);
    if let Some(n) = robot.dof {
        check_joint_counts(lw, r, &robot, home_lit, n);
    }
    if let (Some(h), Some(v)) = (&robot.home, home_lit)
        && robot.dof.is_none_or(|n| h.len() == n)
    {
        let limits = effective_limits(&robot);
        check_in_limits(lw, &robot, limits.as_deref(), h, v.span, Posed::HomePose);
    }
    robot
}

/// A built-in model by name, with its joint count (none for an unknown name, reported).
fn builtin_source(lw: &mut Lower, name: &ast::Ident) -> (RobotSource, Option<usize>) {
    let source = RobotSource::Builtin {
        name: name.name.clone(),
    };
    if let Some(n) = crate::catalogue::builtin_dof(&name.name) {
        return (source, Some(n));
    }
    lw.sink.error(Error::UnknownName {
        kind: NameKind::Model,
        name: name.name.clone(),
        span: name.span,
        candidates: strings(crate::catalogue::BUILTIN_NAMES),
    });
    (source, None)
}

/// A DH table from the robot's `link` rows; its joint count is the number of rows written.
fn dh_source(
    lw: &mut Lower,
    r: &ast::Robot,
    convention: &ast::Ident,
) -> (RobotSource, Option<usize>) {
    let conv = match convention.name.as_str() {
        "standard" => DhConvention::Standard,
        "modified" => DhConvention::Modified,
        other => {
            lw.sink.error(Error::UnknownName {
                kind: NameKind::DhConvention,
                name: other.to_string(),
                span: convention.span,
                candidates: strings(&["standard", "modified"]),
            });
            DhConvention::Standard
        }
    };
    let rows: Vec<&ast::Link> = (r.items.iter())
        .filter_map(|item| match item {
            ast::RobotItem::Link(l) => Some(l),
            _ => None,
        })
        .collect();
    let links = rows.iter().filter_map(|l| lower_link(lw, l)).collect();
    if rows.is_empty() {
        lw.sink.error(Error::DhWithoutLinks { span: r.span });
    }
    let source = RobotSource::Dh {
        convention: conv,
        links,
    };
    (source, Some(rows.len()))
}

/// The items of a robot's body into `robot`, each at most once (`link` rows aside); returns
/// the literal of its home pose.
fn robot_items<'a>(
    lw: &mut Lower,
    r: &'a ast::Robot,
    robot: &mut model::Robot,
) -> Option<&'a ast::Vector> {
    let is_dh = matches!(r.source, ast::RobotSource::Dh { .. });
    let mut seen: Vec<(&str, Span)> = Vec::new();
    let mut home_lit = None;
    let mut idle = None;
    for item in &r.items {
        let (key, span) = match item {
            ast::RobotItem::Link(l) => ("link", l.span),
            ast::RobotItem::Payload(p) => ("payload", p.span),
            ast::RobotItem::Standstill(_, s) => ("standstill", *s),
            ast::RobotItem::Idle(c) => ("idle", c.span),
            ast::RobotItem::Property(p) => (p.key.name.as_str(), p.key.span),
        };
        if key != "link" {
            if let Some((_, first)) = seen.iter().find(|(k, _)| *k == key) {
                lw.sink.error(Error::Duplicate {
                    what: Duplicated::RobotItem {
                        key: key.to_string(),
                        robot: robot.name.clone(),
                    },
                    span,
                    first: *first,
                });
                continue;
            }
            seen.push((key, span));
        }
        match item {
            ast::RobotItem::Link(l) if !is_dh => lw.sink.error(Error::LinkOutsideDh {
                robot: robot.name.clone(),
                span: l.span,
            }),
            ast::RobotItem::Link(_) => {}
            ast::RobotItem::Payload(p) => {
                if let Some(pl) = lower_payload(lw, p) {
                    robot.payload = Some(pl);
                }
            }
            ast::RobotItem::Standstill(modes, _) => lower_modes(lw, robot, modes),
            ast::RobotItem::Idle(c) => idle = Some(c),
            ast::RobotItem::Property(p) => {
                if let Some(v) = robot_property(lw, robot, p) {
                    home_lit = Some(v);
                }
            }
        }
    }
    if let Some(c) = idle {
        let modes: Vec<String> = robot.modes.iter().map(|m| m.name.clone()).collect();
        robot.idle = super::task::idle_power(lw, std::slice::from_ref(c), &robot.name, &modes);
    }
    home_lit
}

/// A `standstill { … }` block: the robot's power-saving modes, each name once.
fn lower_modes(lw: &mut Lower, robot: &mut model::Robot, modes: &[ast::Mode]) {
    for m in modes {
        if let Some(prev) = robot.modes.iter().find(|x| x.name == m.name.name) {
            lw.sink.error(Error::Duplicate {
                what: Duplicated::Mode(m.name.name.clone()),
                span: m.name.span,
                first: prev.span,
            });
            continue;
        }
        let idle = lw.sink.scalar(&m.after, Quantity::Time);
        let idle = lw
            .sink
            .non_negative(idle, m.after.span, "the minimum idle time");
        let power = lw.sink.scalar(&m.power, Quantity::Power);
        let power = lw
            .sink
            .non_negative(power, m.power.span, "the power of a mode");
        if let (Some(min_idle), Some(power)) = (idle, power) {
            robot.modes.push(PowerMode {
                name: m.name.name.clone(),
                min_idle,
                power,
                span: m.span,
            });
        }
    }
}

/// One `key value` or `key { … }` property of a robot; returns the home pose's literal when
/// it is `home`.
fn robot_property<'a>(
    lw: &mut Lower,
    robot: &mut model::Robot,
    p: &'a ast::Property,
) -> Option<&'a ast::Vector> {
    match p.key.name.as_str() {
        "motors" => robot.drives = lower_drives(lw, p),
        "friction" => robot.friction = lower_friction(lw, p),
        "limits" => robot.limits = lower_limits(lw, p),
        "home" => {
            if let Some(ast::Value::Vector(v)) = value(lw, p) {
                robot.home = lw.sink.flat_in(v, None, Quantity::JointPosition);
                return Some(v);
            } else if !matches!(p.value, ast::PropValue::Value(ast::Value::Vector(_))) {
                lw.sink.error(Error::Expected {
                    expected: Expected::HomeVector,
                    span: p.span,
                });
            }
        }
        "gravity" => match value(lw, p) {
            Some(ast::Value::Vector(v)) => {
                let q = Quantity::LinearAcceleration;
                if let Some(g) = lw.sink.fixed(v, 3, q, VectorOf::Gravity) {
                    robot.gravity = [g[0], g[1], g[2]];
                }
            }
            Some(other) => lw.sink.error(Error::Expected {
                expected: Expected::Vector(VectorOf::Gravity),
                span: other.span(),
            }),
            None => {}
        },
        _ => unknown_key(lw, &p.key, Section::Robot, ROBOT_ITEMS),
    }
    None
}

/// Per-joint lists (and the home pose) have one value per joint, or one for all: `n` joints.
fn check_joint_counts(
    lw: &mut Lower,
    r: &ast::Robot,
    robot: &model::Robot,
    home_lit: Option<&ast::Vector>,
    n: usize,
) {
    let count = |v: &Option<PerJoint<f64>>| v.as_ref().and_then(|v| v.count());
    let (d, f, l) = (&robot.drives, &robot.friction, &robot.limits);
    let mut counts: Vec<(&str, Option<usize>, Option<Span>)> = vec![
        ("resistance", count(&d.resistance), d.span),
        ("torque_constant", count(&d.torque_constant), d.span),
        ("back_emf", count(&d.back_emf), d.span),
        ("gear", count(&d.gear), d.span),
        ("rotor_inertia", count(&d.rotor_inertia), d.span),
        ("viscous", count(&f.viscous), f.span),
        ("coulomb", count(&f.coulomb), f.span),
        (
            "position",
            l.position.as_ref().and_then(|v| v.count()),
            l.span,
        ),
        ("velocity", count(&l.velocity), l.span),
        ("acceleration", count(&l.acceleration), l.span),
        ("torque", count(&l.torque), l.span),
    ];
    if let (Some(h), Some(v)) = (&robot.home, home_lit) {
        counts.push(("home", Some(h.len()), Some(v.span)));
    }
    for (what, count, span) in counts {
        if let Some(c) = count
            && c != n
        {
            lw.sink.error(Error::CountMismatch {
                what: Counted::JointList {
                    key: what.to_string(),
                    robot: robot.name.clone(),
                    joints: n,
                },
                found: c,
                span: value_span(r, what).or(span).unwrap_or(r.span),
            });
        }
    }
}

/// The position limits that apply to a robot: the declared ones, else a built-in model's own.
pub(super) fn effective_limits(robot: &model::Robot) -> Option<Vec<(f64, f64)>> {
    if let Some(pos) = &robot.limits.position {
        // A URDF robot's joint count is unknown here: one range for all joints is then
        // checked on the first 64 joint values (more than any serial arm has).
        let n = robot.dof.unwrap_or(match pos {
            PerJoint::Each(v) => v.len(),
            PerJoint::All(_) => 64,
        });
        return (0..n).map(|j| pos.get(j)).collect();
    }
    let n = robot.dof?;
    // Only built-in models have limits of their own (a DH table has none; a URDF file is read
    // by the dynamics stage), from the catalogue: no dynamics model is built here.
    let RobotSource::Builtin { name } = &robot.source else {
        return None;
    };
    let lims = crate::catalogue::builtin_position_limits(name)?.to_vec();
    (lims.len() == n && lims.iter().any(|(lo, hi)| lo.is_finite() || hi.is_finite()))
        .then_some(lims)
}

/// Reports joint values outside the robot's position limits.
pub(super) fn check_in_limits(
    lw: &mut Lower,
    robot: &model::Robot,
    limits: Option<&[(f64, f64)]>,
    q: &[f64],
    span: Span,
    what: Posed,
) -> bool {
    let Some(limits) = limits else {
        return true;
    };
    for (j, &x) in q.iter().enumerate() {
        if let Some(&(lo, hi)) = limits.get(j)
            && (x < lo - 1e-9 || x > hi + 1e-9)
        {
            let angular = !matches!(
                &robot.source,
                RobotSource::Dh { links, .. } if links.get(j).is_some_and(|l| l.kind == JointKind::Prismatic)
            );
            let declared_at = robot
                .limits
                .span
                .filter(|_| robot.limits.position.is_some());
            let builtin = match &robot.source {
                RobotSource::Builtin { name } if declared_at.is_none() => Some(name.clone()),
                _ => None,
            };
            lw.sink.error(Error::OutsideLimits {
                what,
                joint: j,
                value: x,
                limits: (lo, hi),
                angular,
                span,
                declared_at,
                builtin,
            });
            return false;
        }
    }
    true
}

fn per_joint_prop(lw: &mut Lower, p: &ast::Property, q: Quantity) -> Option<PerJoint<f64>> {
    let v = value(lw, p)?;
    lw.sink.per_joint(v, q)
}

/// The span of the value of `motors|friction|limits { key … }` in a robot's body.
fn value_span(r: &ast::Robot, key: &str) -> Option<Span> {
    r.items.iter().find_map(|item| match item {
        ast::RobotItem::Property(p) => match &p.value {
            ast::PropValue::Block(props) => {
                props
                    .iter()
                    .find(|q| q.key.name == key)
                    .map(|q| match &q.value {
                        ast::PropValue::Value(v) => v.span(),
                        _ => q.span,
                    })
            }
            _ => None,
        },
        _ => None,
    })
}

/// The literal of a property, for pointing at one of its elements (the key when there is none).
fn literal(p: &ast::Property) -> ast::Value {
    match &p.value {
        ast::PropValue::Value(v) => v.clone(),
        _ => ast::Value::Home(p.key.span),
    }
}

fn lower_drives(lw: &mut Lower, p: &ast::Property) -> Drives {
    let mut d = Drives {
        span: Some(p.span),
        ..Drives::default()
    };
    let Some(props) = block(lw, p) else { return d };
    no_duplicates(lw, props);
    for q in props {
        match q.key.name.as_str() {
            "resistance" => {
                let v = per_joint_prop(lw, q, Quantity::Resistance);
                d.resistance = lw.sink.positive_each(v, &literal(q), "a motor resistance");
            }
            "torque_constant" => {
                let v = per_joint_prop(lw, q, Quantity::TorqueConstant);
                d.torque_constant = lw.sink.positive_each(v, &literal(q), "a torque constant");
            }
            "back_emf" => {
                let v = per_joint_prop(lw, q, Quantity::BackEmf);
                d.back_emf = lw
                    .sink
                    .non_negative_each(v, &literal(q), "a back-emf constant");
            }
            "gear" => {
                let v = per_joint_prop(lw, q, Quantity::Dimensionless);
                d.gear = lw.sink.positive_each(v, &literal(q), "a gear ratio");
            }
            "rotor_inertia" => {
                let v = per_joint_prop(lw, q, Quantity::Inertia);
                d.rotor_inertia = lw.sink.non_negative_each(v, &literal(q), "a rotor inertia");
            }
            _ => unknown_key(
                lw,
                &q.key,
                Section::Motors,
                &[
                    "resistance",
                    "torque_constant",
                    "back_emf",
                    "gear",
                    "rotor_inertia",
                ],
            ),
        }
    }
    d
}

fn lower_friction(lw: &mut Lower, p: &ast::Property) -> Friction {
    let mut f = Friction {
        span: Some(p.span),
        ..Friction::default()
    };
    let Some(props) = block(lw, p) else { return f };
    no_duplicates(lw, props);
    for q in props {
        match q.key.name.as_str() {
            "viscous" => {
                let v = per_joint_prop(lw, q, Quantity::Viscous);
                f.viscous = lw
                    .sink
                    .non_negative_each(v, &literal(q), "viscous friction");
            }
            "coulomb" => {
                let v = per_joint_prop(lw, q, Quantity::JointTorque);
                f.coulomb = lw
                    .sink
                    .non_negative_each(v, &literal(q), "Coulomb friction");
            }
            _ => unknown_key(lw, &q.key, Section::Friction, &["viscous", "coulomb"]),
        }
    }
    f
}

fn lower_limits(lw: &mut Lower, p: &ast::Property) -> Limits {
    let mut l = Limits {
        span: Some(p.span),
        ..Limits::default()
    };
    let Some(props) = block(lw, p) else { return l };
    no_duplicates(lw, props);
    for q in props {
        match q.key.name.as_str() {
            "position" => {
                if let Some(v) = value(lw, q) {
                    l.position = lw.sink.ranges(v, Quantity::JointPosition);
                }
            }
            "velocity" => {
                let v = per_joint_prop(lw, q, Quantity::JointVelocity);
                l.velocity = lw.sink.positive_each(v, &literal(q), "a velocity limit");
            }
            "acceleration" => {
                let v = per_joint_prop(lw, q, Quantity::JointAcceleration);
                l.acceleration = lw
                    .sink
                    .positive_each(v, &literal(q), "an acceleration limit");
            }
            "torque" => {
                let v = per_joint_prop(lw, q, Quantity::JointTorque);
                l.torque = lw.sink.positive_each(v, &literal(q), "a torque limit");
            }
            _ => unknown_key(
                lw,
                &q.key,
                Section::Limits,
                &["position", "velocity", "acceleration", "torque"],
            ),
        }
    }
    l
}

fn inertia6(lw: &mut Lower, v: &ast::Vector) -> Option<[f64; 6]> {
    let xs = lw.sink.flat_in(v, None, Quantity::Inertia)?;
    match xs.as_slice() {
        [a, b, c] => Some([*a, *b, *c, 0.0, 0.0, 0.0]),
        [a, b, c, d, e, f] => Some([*a, *b, *c, *d, *e, *f]),
        _ => {
            lw.sink.error(Error::CountMismatch {
                what: Counted::Inertia,
                found: xs.len(),
                span: v.span,
            });
            None
        }
    }
}

fn lower_payload(lw: &mut Lower, p: &ast::Payload) -> Option<Payload> {
    let m = lw.sink.scalar(&p.mass, Quantity::Mass);
    let mass = lw.sink.positive(m, p.mass.span, "the payload mass");
    let com = lw
        .sink
        .fixed(&p.com, 3, Quantity::Length, VectorOf::CentreOfMass);
    let inertia = match &p.inertia {
        Some(v) => Some(inertia6(lw, v)?),
        None => None,
    };
    let (mass, com) = (mass?, com?);
    Some(Payload {
        mass,
        com: [com[0], com[1], com[2]],
        inertia,
        span: p.span,
    })
}

fn lower_link(lw: &mut Lower, l: &ast::Link) -> Option<DhLink> {
    let kind = match &l.kind {
        None => JointKind::Revolute,
        Some(k) if k.name == "revolute" => JointKind::Revolute,
        Some(k) if k.name == "prismatic" => JointKind::Prismatic,
        Some(k) => {
            lw.sink.error(Error::UnknownName {
                kind: NameKind::JointType,
                name: k.name.clone(),
                span: k.span,
                candidates: strings(&["revolute", "prismatic"]),
            });
            return None;
        }
    };
    no_duplicates(lw, &l.props);
    let mut link = DhLink {
        kind,
        a: 0.0,
        alpha: 0.0,
        d: 0.0,
        theta: 0.0,
        mass: 0.0,
        com: [0.0; 3],
        inertia: [0.0; 6],
        span: l.span,
    };
    let before = lw.sink.errors.len();
    let mut has_mass = false;
    for q in &l.props {
        match q.key.name.as_str() {
            "a" | "d" | "alpha" | "theta" | "mass" => {
                let Some(x) = lit(lw, q) else { continue };
                let quantity = match q.key.name.as_str() {
                    "a" | "d" => Quantity::Length,
                    "mass" => Quantity::Mass,
                    _ => Quantity::Angle,
                };
                let Some(v) = lw.sink.scalar(x, quantity) else {
                    continue;
                };
                match q.key.name.as_str() {
                    "a" => link.a = v,
                    "d" => link.d = v,
                    "alpha" => link.alpha = v,
                    "theta" => link.theta = v,
                    _ => {
                        has_mass = true;
                        let _ = lw.sink.non_negative(Some(v), x.span, "a link mass");
                        link.mass = v;
                    }
                }
            }
            "com" => match value(lw, q) {
                Some(ast::Value::Vector(v)) => {
                    let com = VectorOf::CentreOfMass;
                    if let Some(c) = lw.sink.fixed(v, 3, Quantity::Length, com) {
                        link.com = [c[0], c[1], c[2]];
                    }
                }
                Some(other) => lw.sink.error(Error::Expected {
                    expected: Expected::Vector(VectorOf::CentreOfMass),
                    span: other.span(),
                }),
                None => {}
            },
            "inertia" => match value(lw, q) {
                Some(ast::Value::Vector(v)) => {
                    if let Some(i) = inertia6(lw, v) {
                        link.inertia = i;
                    }
                }
                Some(other) => lw.sink.error(Error::Expected {
                    expected: Expected::Vector(VectorOf::Inertia),
                    span: other.span(),
                }),
                None => {}
            },
            _ => unknown_key(
                lw,
                &q.key,
                Section::Link,
                &["a", "alpha", "d", "theta", "mass", "com", "inertia"],
            ),
        }
    }
    if !has_mass {
        lw.sink.error(Error::LinkWithoutMass { span: l.span });
    }
    (lw.sink.errors.len() == before).then_some(link)
}
