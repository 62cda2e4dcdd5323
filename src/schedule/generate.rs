//! Deterministic generated cells for tests and benchmarks.
//!
//! In: sizes (robots, tasks per robot, operations per task, zones) and a seed. Out: a [`Cell`]
//! shaped like the paper's case study: every operation has a given convex energy function
//! `c / d + k d^2` on `[T0, 3 T0]`, about half of them occupy one zone, and each robot's last task
//! may start only after its other tasks (so the solver chooses the order of the others).
//! The same arguments always give the same cell (a fixed linear congruential generator).
//!
//! Two topologies:
//! - [`cell`]: each zone operation draws its zone uniformly among all zones, so with 10 robots
//!   and 8 zones every zone is shared by about 7 robots — a dense graph of interacting robots,
//!   kept as a stress test.
//! - [`line`]: the robots stand in a line and each zone is shared by 2 (sometimes 3) consecutive
//!   robots; a zone operation picks one of the zones its robot touches. The robot graph (an edge
//!   where two robots share a zone) then has an average degree of about 2, as in the public
//!   benchmark generator of Bukata et al. (2017, CTU-IIG GeneratorOfRoboticCells; its
//!   configurations ask for an average degree of 1.8–2.4 and 10–20 collisions), where a zone is
//!   shared by neighbouring robots. Energy functions and tasks are drawn as in [`cell`].

use crate::model::*;
use crate::span::{SourceMap, Span};

/// Sizes of a generated cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shape {
    /// Robots.
    pub robots: usize,
    /// Tasks per robot.
    pub tasks: usize,
    /// Operations per task.
    pub ops: usize,
    /// Zones.
    pub zones: usize,
}

struct Lcg(u64);

impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        ((self.0 >> 11) as f64) / (1u64 << 53) as f64
    }
}

/// A generated cell, every zone open to every robot (see the module docs).
pub fn cell(shape: Shape, seed: u64) -> Cell {
    let sizes = vec![vec![shape.ops; shape.tasks]; shape.robots];
    cell_with_sizes(&sizes, shape.zones, seed)
}

/// A generated cell with the robots in a line, each zone shared by 2 or 3 consecutive robots
/// (see the module docs).
pub fn line(shape: Shape, seed: u64) -> Cell {
    let sizes = vec![vec![shape.ops; shape.tasks]; shape.robots];
    let touched = line_zones(shape.robots, shape.zones, seed);
    let mut c = generated(&sizes, shape.zones, seed, &touched);
    c.name = format!("{} in a line", c.name);
    c
}

/// The robots each zone of a line cell is shared by: zone `z` starts at robot
/// `round(z (robots - 2) / (zones - 1))`, spreading the zones evenly along the line, and spans
/// 2 robots, or 3 with probability 1/3 (drawn from the seed).
pub fn line_zone_robots(robots: usize, zones: usize, seed: u64) -> Vec<Vec<usize>> {
    let mut rng = Lcg(seed ^ 0x5DEE_CE66_D1CE_4E5B);
    (0..zones)
        .map(|z| {
            let width = if rng.next() < 1.0 / 3.0 { 3 } else { 2 };
            if robots < 2 {
                return (0..robots).collect();
            }
            let first = if zones > 1 {
                ((z * (robots - 2)) as f64 / (zones - 1) as f64).round() as usize
            } else {
                0
            };
            let last = (first + width - 1).min(robots - 1);
            let first = last.saturating_sub(width - 1).min(first);
            (first..=last).collect()
        })
        .collect()
}

/// Per robot, the zones it touches in a line cell.
fn line_zones(robots: usize, zones: usize, seed: u64) -> Vec<Vec<usize>> {
    let mut touched = vec![Vec::new(); robots];
    for (z, rs) in line_zone_robots(robots, zones, seed).iter().enumerate() {
        for &r in rs {
            touched[r].push(z);
        }
    }
    touched
}

/// The paper's case-study shape: 4 robots, 3 tasks each of 1 to 5 operations, 40 operations,
/// 3 zones; each robot's third task after its other two.
pub fn paper_like(seed: u64) -> Cell {
    let sizes = vec![vec![4, 5, 1], vec![3, 4, 3], vec![5, 2, 3], vec![4, 4, 2]];
    cell_with_sizes(&sizes, 3, seed)
}

/// A generated cell with `sizes[r][t]` operations in task `t` of robot `r`.
pub fn cell_with_sizes(sizes: &[Vec<usize>], zones: usize, seed: u64) -> Cell {
    let all: Vec<usize> = (0..zones).collect();
    generated(sizes, zones, seed, &vec![all; sizes.len()])
}

/// The generator: `touched[r]` lists the zones robot `r`'s operations may occupy. The random
/// draws are the same whatever `touched` is (a zone operation maps its draw onto its robot's
/// zones), so [`cell`] and [`line`] of one seed share every energy function.
fn generated(sizes: &[Vec<usize>], zones: usize, seed: u64, touched: &[Vec<usize>]) -> Cell {
    let shape = Shape {
        robots: sizes.len(),
        tasks: sizes.iter().map(Vec::len).max().unwrap_or(0),
        ops: sizes.iter().flatten().copied().max().unwrap_or(0),
        zones,
    };
    let mut rng = Lcg(seed ^ 0x9E37_79B9_7F4A_7C15);
    let span = Span::default();
    let zones: Vec<Zone> = (0..shape.zones)
        .map(|z| Zone {
            name: format!("z{}", z + 1),
            span,
        })
        .collect();
    let mut robots = Vec::new();
    let mut operations = Vec::new();
    let mut tasks = Vec::new();
    let mut precedences = Vec::new();
    for (r, robot_sizes) in sizes.iter().enumerate() {
        let rname = format!("R{}", r + 1);
        robots.push(Robot::new(
            rname.clone(),
            RobotSource::Builtin {
                name: "puma560".into(),
            },
            Some(6),
            span,
        ));
        let first_task = tasks.len();
        let ntasks = robot_sizes.len();
        for (t, &nops) in robot_sizes.iter().enumerate() {
            let tid = TaskId(tasks.len());
            let mut ids = Vec::new();
            for o in 0..nops {
                let t0 = 1.0 + 3.0 * rng.next();
                let c = (10.0 + 50.0 * rng.next()) * t0;
                let k = 0.05 * rng.next();
                let mine = touched.get(r).map_or(&[][..], Vec::as_slice);
                let in_zone = shape.zones > 0 && rng.next() < 0.5;
                let u = rng.next();
                // With every zone open this is the original draw `u * zones`, byte for byte.
                let z = mine
                    .get((u * mine.len() as f64) as usize % mine.len().max(1))
                    .copied();
                let in_zone = in_zone && z.is_some();
                operations.push(Operation {
                    name: format!("t{}o{}", t + 1, o + 1),
                    robot: RobotId(r),
                    robot_name: rname.clone(),
                    task: tid,
                    kind: OperationKind::Given(EnergyFunction::Polynomial {
                        terms: vec![(-1, c), (2, k)],
                        min: t0,
                        max: 3.0 * t0,
                    }),
                    zones: match z {
                        Some(z) if in_zone => vec![ZoneId(z)],
                        _ => vec![],
                    },
                    duration: DurationBounds::default(),
                    idle: None,
                    span,
                });
                ids.push(OpId(operations.len() - 1));
            }
            tasks.push(Task {
                name: format!("t{}", t + 1),
                robot: RobotId(r),
                robot_name: rname.clone(),
                ops: ids,
                span,
            });
        }
        if ntasks >= 2 {
            let last = TaskId(first_task + ntasks - 1);
            for t in first_task..first_task + ntasks - 1 {
                precedences.push(Precedence {
                    before: Node::Task(TaskId(t)),
                    after: Node::Task(last),
                    lag: 0.0,
                    span,
                });
            }
        }
    }
    Cell {
        name: format!(
            "generated: {} robots, {} operations, {} zones (seed {seed})",
            shape.robots,
            operations.len(),
            shape.zones
        ),
        settings: Settings::default(),
        robots,
        zones,
        operations,
        tasks,
        precedences,
        sources: SourceMap::default(),
    }
}
