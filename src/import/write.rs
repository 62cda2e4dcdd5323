//! A [`CyclicCell`] as `.cell` text (`cellc import`): the cyclic-cell syntax of
//! `docs/language.md`, "Cyclic cells".
//!
//! In: a cell read from a dataset. Out: the text of one `.cell` file, and the model that text
//! must lower to ([`as_written`]); [`differences`] compares two models field by field, so that
//! `cellc import` writes only a file that lowers back to what it read.
//!
//! Names: robots and power modes keep their names where they are identifiers, else a close one
//! (`Robot 0` → `Robot_0`; the original is a comment); activities are `a<aid>`, points
//! `p<point>`. Names and descriptions of the dataset, instance, robots, activities and
//! inter-robot operations are kept as comments. Activities are written in the order of their ids when that keeps the order of
//! the statics and of the dynamics (the generated datasets number them around the cycle), else
//! statics first; `id N` is written wherever the default (the position) differs. Numbers are
//! written in Rust's shortest form that reads back to the same `f64`, in SI units.

use std::collections::HashSet;
use std::fmt::Write as _;

use super::Operation;
use crate::model::cyclic::{ActRef, CyclicCell, CyclicRobot, ModeRef};

/// Why a cell cannot be written.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum WriteError {
    /// A movement's energy function has a term the language cannot write (`d^k`, |k| ≤ 9).
    #[error(
        "the energy function of {label} has a term of degree {degree}; a .cell file writes degrees -9 to 9"
    )]
    Degree {
        /// `robot.aN#mM`.
        label: String,
        /// The degree.
        degree: i32,
    },
}

/// What the cell is called in the header comment.
#[derive(Debug, Clone, Default)]
pub struct Origin {
    /// The dataset file as given.
    pub file: String,
    /// The instance's index in it.
    pub index: usize,
    /// The dataset's name and description.
    pub dataset: Vec<String>,
    /// The instance's inter-robot operations (their names and descriptions are comments).
    pub operations: Vec<Operation>,
}

/// `name` as a word of the language: letters, digits and `_`, starting with a letter or `_`
/// (every other character becomes `_`).
fn word(name: &str) -> String {
    let mut id: String = name
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    if id.is_empty() || id.starts_with(|c: char| c.is_ascii_digit()) {
        id.insert(0, '_');
    }
    id
}

/// An identifier for `name`: its [`word`], not in `taken` (a suffix `_2`, `_3`, … makes it
/// unique).
pub fn identifier(name: &str, taken: &HashSet<String>) -> String {
    let id = word(name);
    if !taken.contains(&id) {
        return id;
    }
    (2..)
        .map(|k| format!("{id}_{k}"))
        .find(|c| !taken.contains(c))
        .unwrap_or(id)
}

/// Identifiers for `names`, in order: a name that is an identifier already keeps it (its
/// first occurrence), so that it means the same thing in the dataset and in the cell; the
/// others are made into identifiers that none of those take.
pub fn identifiers<'a>(names: impl IntoIterator<Item = &'a str>) -> Vec<String> {
    let names: Vec<&str> = names.into_iter().collect();
    let mut taken: HashSet<String> = HashSet::new();
    let kept: Vec<bool> = (names.iter())
        .map(|&n| word(n) == n && taken.insert(n.to_string()))
        .collect();
    let mut out = Vec::with_capacity(names.len());
    for (&n, keep) in names.iter().zip(kept) {
        if keep {
            out.push(n.to_string());
        } else {
            let id = identifier(n, &taken);
            taken.insert(id.clone());
            out.push(id);
        }
    }
    out
}

/// Robot names and, per robot, mode names as identifiers.
fn names(cell: &CyclicCell) -> (Vec<String>, Vec<Vec<String>>) {
    let robots = identifiers(cell.robots.iter().map(|r| r.name.as_str()));
    let modes = (cell.robots.iter())
        .map(|r| identifiers(r.modes.iter().map(|m| m.name.as_str())))
        .collect();
    (robots, modes)
}

/// The order a robot's activities are written in.
fn order(robot: &CyclicRobot, r: usize) -> Vec<ActRef> {
    let mut acts: Vec<(u32, ActRef)> = robot
        .statics
        .iter()
        .enumerate()
        .map(|(i, s)| (s.id, ActRef::Static(r, i)))
        .chain(
            robot
                .dynamics
                .iter()
                .enumerate()
                .map(|(i, d)| (d.id, ActRef::Dynamic(r, i))),
        )
        .collect();
    let file_order: Vec<ActRef> = acts.iter().map(|a| a.1).collect();
    acts.sort_by_key(|a| a.0);
    let by_id: Vec<ActRef> = acts.into_iter().map(|a| a.1).collect();
    let keeps = |pick: fn(&ActRef) -> bool| {
        let idx: Vec<usize> = by_id
            .iter()
            .filter(|a| pick(a))
            .map(|a| match a {
                ActRef::Static(_, i) | ActRef::Dynamic(_, i) => *i,
            })
            .collect();
        idx.windows(2).all(|w| w[0] < w[1])
    };
    if keeps(|a| matches!(a, ActRef::Static(..))) && keeps(|a| matches!(a, ActRef::Dynamic(..))) {
        by_id
    } else {
        file_order
    }
}

/// A comment line (newlines folded) or nothing.
fn comment(out: &mut String, indent: &str, parts: &[Option<&str>]) {
    let text: Vec<String> = parts
        .iter()
        .flatten()
        .map(|t| t.split_whitespace().collect::<Vec<_>>().join(" "))
        .filter(|t| !t.is_empty())
        .collect();
    if !text.is_empty() {
        let _ = writeln!(out, "{indent}// {}", text.join(": "));
    }
}

/// ` id N` when `id` is not the default `position`.
fn id(id: u32, position: usize) -> String {
    if usize::try_from(id).ok() == Some(position) {
        String::new()
    } else {
        format!(" id {id}")
    }
}

/// A string literal.
fn quoted(s: &str) -> String {
    let mut q = String::from("\"");
    for c in s.chars() {
        match c {
            '"' | '\\' => {
                q.push('\\');
                q.push(c);
            }
            '\n' | '\r' | '\t' => q.push(' '),
            c => q.push(c),
        }
    }
    q.push('"');
    q
}

/// The `.cell` text of `cell`.
pub fn to_cell(cell: &CyclicCell, origin: &Origin) -> Result<String, WriteError> {
    let (robots, modes) = names(cell);
    let mut out = String::new();
    let _ = writeln!(
        out,
        "// Written by `cellc import` from {}, instance {}.",
        origin.file, origin.index
    );
    for d in &origin.dataset {
        comment(&mut out, "", &[Some(d)]);
    }
    comment(&mut out, "", &[cell.desc.as_deref()]);
    let _ = writeln!(out, "cell {} {{", quoted(&cell.name));
    let _ = writeln!(out, "    cycle {} s", cell.cycle);
    let _ = writeln!(out, "}}");
    // Activity positions in the written order, for the default ids.
    let mut position = 0usize;
    for (r, robot) in cell.robots.iter().enumerate() {
        out.push('\n');
        comment(&mut out, "", &[robot.desc.as_deref()]);
        if robots[r] != robot.name {
            comment(&mut out, "", &[Some(&robot.name)]);
        }
        let _ = writeln!(out, "robot {}: cyclic {{", robots[r]);
        let _ = writeln!(out, "    standstill {{");
        for (k, m) in robot.modes.iter().enumerate() {
            let _ = write!(
                out,
                "        {}{} after {} s",
                modes[r][k],
                id(m.id, k),
                m.min_idle
            );
            if let Some(p) = m.power {
                let _ = write!(out, " at {p} W");
            }
            if modes[r][k] != m.name {
                let _ = write!(out, "  // {}", m.name);
            }
            out.push('\n');
        }
        let _ = writeln!(out, "    }}");
        for a in order(robot, r) {
            match a {
                ActRef::Static(_, i) => stay(&mut out, robot, i, position, &modes[r]),
                ActRef::Dynamic(_, i) => travel(&mut out, cell, r, i, position)?,
            }
            position += 1;
        }
        let _ = writeln!(out, "}}");
    }
    links(&mut out, cell, &robots, &origin.operations);
    Ok(out)
}

/// `stay …` of static activity `i` of `robot`, the `position`-th activity of the cell;
/// `modes` the names of the robot's modes.
fn stay(out: &mut String, robot: &CyclicRobot, i: usize, position: usize, modes: &[String]) {
    let s = &robot.statics[i];
    comment(out, "    ", &[s.name.as_deref(), s.desc.as_deref()]);
    let _ = write!(out, "    stay a{}{} {} s", s.id, id(s.id, position), s.min);
    if s.max != s.min {
        let _ = write!(out, " .. {} s", s.max);
    }
    out.push_str(" at ");
    for (l, loc) in s.locations.iter().enumerate() {
        if l > 0 {
            out.push_str(", ");
        }
        let _ = write!(out, "p{}{}", loc.point, id(loc.id, l));
        // The location's own powers: those that differ from the mode's.
        let own: Vec<String> = robot
            .modes
            .iter()
            .enumerate()
            .filter_map(|(k, m)| {
                let p = loc.power.get(k).copied().flatten()?;
                (Some(p) != m.power).then(|| format!("{} {p} W", modes[k]))
            })
            .collect();
        if !own.is_empty() {
            let _ = write!(out, " ({})", own.join(", "));
        }
    }
    if robot.last == i {
        out.push_str(" last");
    }
    out.push('\n');
}

/// `move … { … }` of dynamic activity `i` of robot `r`.
fn travel(
    out: &mut String,
    cell: &CyclicCell,
    r: usize,
    i: usize,
    position: usize,
) -> Result<(), WriteError> {
    let robot = &cell.robots[r];
    let d = &robot.dynamics[i];
    comment(out, "    ", &[d.name.as_deref(), d.desc.as_deref()]);
    let _ = writeln!(
        out,
        "    move a{}{} a{} -> a{} {{",
        d.id,
        id(d.id, position),
        robot.statics[d.from].id,
        robot.statics[d.to].id
    );
    for (k, m) in d.movements.iter().enumerate() {
        let from = robot.statics[d.from].locations[m.from_loc].point;
        let to = robot.statics[d.to].locations[m.to_loc].point;
        let label = cell.mode_label(ModeRef::Movement {
            robot: r,
            act: i,
            mov: k,
        });
        let _ = writeln!(
            out,
            "        p{from} -> p{to}{} energy {} for {} s .. {} s",
            id(m.id, k),
            polynomial(&m.energy, &label)?,
            m.min,
            m.max
        );
    }
    let _ = writeln!(out, "    }}");
    Ok(())
}

/// Lags, compatible pairs and collisions.
fn links(out: &mut String, cell: &CyclicCell, robots: &[String], operations: &[Operation]) {
    let act = |a: ActRef| -> String {
        match a {
            ActRef::Static(r, i) => format!("{}.a{}", robots[r], cell.robots[r].statics[i].id),
            ActRef::Dynamic(r, i) => format!("{}.a{}", robots[r], cell.robots[r].dynamics[i].id),
        }
    };
    let alt = |m: ModeRef| -> String {
        match m {
            ModeRef::Location { robot, act: i, loc } => format!(
                "{} at p{}",
                act(m.activity()),
                cell.robots[robot].statics[i].locations[loc].point
            ),
            ModeRef::Movement { robot, act: i, mov } => {
                let rb = &cell.robots[robot];
                let d = &rb.dynamics[i];
                let mv = &d.movements[mov];
                format!(
                    "{} at p{} -> p{}",
                    act(m.activity()),
                    rb.statics[d.from].locations[mv.from_loc].point,
                    rb.statics[d.to].locations[mv.to_loc].point
                )
            }
        }
    };
    let lag = |l: &crate::model::cyclic::TimeLag| -> String {
        let h = if l.height == 0 {
            String::new()
        } else {
            format!(" height {}", l.height)
        };
        format!("lag {} -> {} {} s{h}\n", act(l.from), act(l.to), l.length)
    };
    let group = |g: &[(ModeRef, ModeRef)]| -> String {
        if g.is_empty() {
            return "compatible {}\n".to_string();
        }
        let pairs: String = g
            .iter()
            .map(|(a, b)| format!("    {}, {}\n", alt(*a), alt(*b)))
            .collect();
        format!("compatible {{\n{pairs}}}\n")
    };
    // Operation by operation, under their names; then what no operation holds.
    let mut lag_done = vec![false; cell.lags.len()];
    let mut group_done = vec![false; cell.compatibility.len()];
    for op in operations {
        out.push('\n');
        comment(out, "", &[op.name.as_deref(), op.desc.as_deref()]);
        let mut any = false;
        for (i, l) in cell
            .lags
            .iter()
            .enumerate()
            .take(op.lags.end)
            .skip(op.lags.start)
        {
            out.push_str(&lag(l));
            lag_done[i] = true;
            any = true;
        }
        if let Some(k) = op.compatibility
            && let Some(g) = cell.compatibility.get(k)
        {
            if any {
                out.push('\n');
            }
            out.push_str(&group(g));
            group_done[k] = true;
        }
    }
    let rest: Vec<&crate::model::cyclic::TimeLag> = cell
        .lags
        .iter()
        .zip(&lag_done)
        .filter(|(_, done)| !**done)
        .map(|(l, _)| l)
        .collect();
    if !rest.is_empty() {
        out.push('\n');
    }
    for l in rest {
        out.push_str(&lag(l));
    }
    for (g, done) in cell.compatibility.iter().zip(&group_done) {
        if !done {
            out.push('\n');
            out.push_str(&group(g));
        }
    }
    if !cell.collisions.is_empty() {
        out.push('\n');
    }
    for c in &cell.collisions {
        let _ = writeln!(out, "collision {}, {}", alt(c.a), alt(c.b));
    }
}

/// `Σ c_k d^k` in the language: `36796 J*s * d^-1 - 5448.9 J + 962.74 J/s * d`.
fn polynomial(terms: &[(i32, f64)], label: &str) -> Result<String, WriteError> {
    let mut s = String::new();
    for (n, &(k, c)) in terms.iter().enumerate() {
        if !(-9..=9).contains(&k) {
            return Err(WriteError::Degree {
                label: label.to_string(),
                degree: k,
            });
        }
        let negative = c.is_sign_negative();
        if n == 0 {
            let _ = write!(s, "{c}");
        } else {
            let _ = write!(s, " {} {}", if negative { '-' } else { '+' }, c.abs());
        }
        let _ = match k {
            0 => write!(s, " J"),
            1 => write!(s, " J/s * d"),
            -1 => write!(s, " J*s * d^-1"),
            k if k > 1 => write!(s, " J/s^{k} * d^{k}"),
            k => write!(s, " J*s^{} * d^{k}", -k),
        };
    }
    Ok(s)
}

/// The model [`to_cell`]'s text lowers to: `cell` with the names the file uses (activities
/// `a<aid>`), without the descriptions (comments in the file), points numbered in the order
/// the file writes their locations.
pub fn as_written(cell: &CyclicCell) -> CyclicCell {
    let (robots, modes) = names(cell);
    let mut c = cell.clone();
    c.desc = None;
    // Points: in the order of the written statics' locations.
    let mut next = 0u32;
    for (r, robot) in c.robots.iter_mut().enumerate() {
        robot.name = robots[r].clone();
        robot.desc = None;
        for (k, m) in robot.modes.iter_mut().enumerate() {
            m.name = modes[r][k].clone();
        }
        for s in robot.statics.iter_mut() {
            s.name = Some(format!("a{}", s.id));
            s.desc = None;
            for l in s.locations.iter_mut() {
                l.point = next;
                next += 1;
            }
        }
        for d in robot.dynamics.iter_mut() {
            d.name = Some(format!("a{}", d.id));
            d.desc = None;
        }
    }
    c
}

/// Every field in which `a` and `b` differ (spans aside), as `path: a vs b`; empty when equal.
pub fn differences(a: &CyclicCell, b: &CyclicCell) -> Vec<String> {
    let mut out = Vec::new();
    let mut eq = |path: String, x: String, y: String| {
        if x != y {
            out.push(format!("{path}: {x} vs {y}"));
        }
    };
    eq("name".into(), a.name.clone(), b.name.clone());
    eq(
        "desc".into(),
        format!("{:?}", a.desc),
        format!("{:?}", b.desc),
    );
    eq("cycle".into(), a.cycle.to_string(), b.cycle.to_string());
    eq(
        "robots".into(),
        a.robots.len().to_string(),
        b.robots.len().to_string(),
    );
    for (r, (x, y)) in a.robots.iter().zip(&b.robots).enumerate() {
        let p = format!("robot {r}");
        eq(format!("{p} name"), x.name.clone(), y.name.clone());
        eq(
            format!("{p} desc"),
            format!("{:?}", x.desc),
            format!("{:?}", y.desc),
        );
        eq(format!("{p} last"), x.last.to_string(), y.last.to_string());
        let modes = |m: &[crate::model::cyclic::PowerMode]| -> Vec<String> {
            m.iter()
                .map(|m| format!("{} {} {} {:?}", m.id, m.name, m.min_idle, m.power))
                .collect()
        };
        eq(
            format!("{p} modes"),
            modes(&x.modes).join("; "),
            modes(&y.modes).join("; "),
        );
        let (sx, sy) = (static_fields(x), static_fields(y));
        eq(
            format!("{p} statics"),
            sx.len().to_string(),
            sy.len().to_string(),
        );
        for (i, (u, v)) in sx.iter().zip(&sy).enumerate() {
            eq(format!("{p} static {i}"), u.clone(), v.clone());
        }
        let (dx, dy) = (dynamic_fields(x), dynamic_fields(y));
        eq(
            format!("{p} dynamics"),
            dx.len().to_string(),
            dy.len().to_string(),
        );
        for (i, (u, v)) in dx.iter().zip(&dy).enumerate() {
            eq(format!("{p} dynamic {i}"), u.clone(), v.clone());
        }
    }
    let lags = |c: &CyclicCell| -> Vec<String> {
        c.lags
            .iter()
            .map(|l| format!("{:?}->{:?} {} {}", l.from, l.to, l.length, l.height))
            .collect()
    };
    eq("lags".into(), lags(a).join("; "), lags(b).join("; "));
    eq(
        "compatibility".into(),
        format!("{:?}", a.compatibility),
        format!("{:?}", b.compatibility),
    );
    let coll = |c: &CyclicCell| -> Vec<String> {
        c.collisions
            .iter()
            .map(|k| format!("{:?}/{:?}", k.a, k.b))
            .collect()
    };
    eq("collisions".into(), coll(a).join("; "), coll(b).join("; "));
    out
}

/// A robot's static activities, one line each, for [`differences`].
fn static_fields(r: &CyclicRobot) -> Vec<String> {
    r.statics
        .iter()
        .map(|s| {
            let locs: Vec<String> = s
                .locations
                .iter()
                .map(|l| format!("{}@{} {:?}", l.id, l.point, l.power))
                .collect();
            format!(
                "a{} {:?} {:?} [{}, {}] {}",
                s.id,
                s.name,
                s.desc,
                s.min,
                s.max,
                locs.join(" ")
            )
        })
        .collect()
}

/// A robot's dynamic activities, one line each, for [`differences`].
fn dynamic_fields(r: &CyclicRobot) -> Vec<String> {
    r.dynamics
        .iter()
        .map(|d| {
            let movs: Vec<String> = d
                .movements
                .iter()
                .map(|m| {
                    format!(
                        "m{} {}->{} [{}, {}] {:?}",
                        m.id, m.from_loc, m.to_loc, m.min, m.max, m.energy
                    )
                })
                .collect();
            format!(
                "a{} {:?} {:?} {}->{} {}",
                d.id,
                d.name,
                d.desc,
                d.from,
                d.to,
                movs.join(" ")
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_name_that_is_an_identifier_keeps_it_whatever_comes_first() {
        // `R x` would become `R_x`, the name of the next robot.
        assert_eq!(
            identifiers(["R x", "R_x", "R_x"]),
            ["R_x_2", "R_x", "R_x_3"]
        );
        assert_eq!(identifiers(["a", "a b", "a_b"]), ["a", "a_b_2", "a_b"]);
    }

    #[test]
    fn identifiers_are_words_and_unique() {
        let mut taken = HashSet::new();
        assert_eq!(identifier("Robot 0", &taken), "Robot_0");
        assert_eq!(identifier("bus-power-off", &taken), "bus_power_off");
        assert_eq!(identifier("pid 3", &taken), "pid_3");
        assert_eq!(identifier("0x", &taken), "_0x");
        assert_eq!(identifier("", &taken), "_");
        taken.insert("Robot_0".to_string());
        assert_eq!(identifier("Robot.0", &taken), "Robot_0_2");
    }

    #[test]
    fn polynomials_in_the_language() {
        let t = [
            (-1, 36796.0),
            (0, -5448.9),
            (1, 962.74),
            (2, 0.5),
            (-3, 1e-3),
        ];
        assert_eq!(
            polynomial(&t, "x").unwrap(),
            "36796 J*s * d^-1 - 5448.9 J + 962.74 J/s * d + 0.5 J/s^2 * d^2 + 0.001 J*s^3 * d^-3"
        );
        assert!(polynomial(&[(12, 1.0)], "x").is_err());
    }
}
