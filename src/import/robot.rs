//! One `<robot>` of a dataset: power-saving modes, static and dynamic activities, resolved.

use std::collections::HashMap;

use roxmltree::Node;

use super::{BoxedDiagnostic, Res, Walker, parse_decimal};
use crate::model::cyclic::{
    CyclicRobot, DEGREES, DynamicActivity, EnergyFault, Location, MAX_ENERGY, MAX_POWER, Movement,
    PowerMode, StaticActivity, energy_fault,
};

impl Walker {
    /// A robot; `aids` and `points` collect the instance's activity ids and points (both unique
    /// in an instance).
    pub(crate) fn robot<'a, 'i>(
        &self,
        n: Node<'a, 'i>,
        index: usize,
        aids: &mut HashMap<u32, Node<'a, 'i>>,
        points: &mut HashMap<u32, Node<'a, 'i>>,
    ) -> Res<CyclicRobot> {
        let kids = self.children(
            n,
            &["name", "desc", "activities", "power-saving-modes"],
            &[],
        )?;
        let name = self
            .opt_text(n, &kids, "name")?
            .unwrap_or_else(|| format!("robot{index}"));
        let desc = self.opt_text(n, &kids, "desc")?;
        let modes_el = self
            .one(n, &kids, "power-saving-modes", true)?
            .ok_or_else(|| self.err(n, "power-saving-modes"))?;
        let modes = self.modes(modes_el)?;
        let acts = self
            .one(n, &kids, "activities", true)?
            .ok_or_else(|| self.err(n, "activities"))?;
        let items = self.children(acts, &["static-activity", "dynamic-activity"], &[])?;
        let mut statics = Vec::new();
        let mut last = Vec::new();
        for s in items
            .iter()
            .filter(|s| s.tag_name().name() == "static-activity")
        {
            let (act, is_last) = self.static_activity(*s, &modes, aids, points)?;
            if is_last {
                last.push(*s);
            }
            statics.push(act);
        }
        let mut dynamics = Vec::new();
        for d in items
            .iter()
            .filter(|d| d.tag_name().name() == "dynamic-activity")
        {
            dynamics.push(self.dynamic_activity(*d, &statics, aids)?);
        }
        if statics.is_empty() || dynamics.is_empty() {
            return Err(self.err(
                acts,
                "a robot needs at least one static and one dynamic activity",
            ));
        }
        let last = match last.as_slice() {
            [one] => statics
                .iter()
                .position(|s| s.span == self.span(*one))
                .unwrap_or(0),
            [] => {
                return Err(self
                    .err(
                        n,
                        format!(
                            "robot `{name}` has no static activity with last_in_cycle=\"true\""
                        ),
                    )
                    .with_hint("mark the static activity that closes the robot's cycle"));
            }
            [_, second, ..] => {
                return Err(self.err(
                    *second,
                    "a second static activity with last_in_cycle=\"true\" in one robot",
                ));
            }
        };
        self.check_flow(acts, &statics, &dynamics)?;
        Ok(CyclicRobot {
            name,
            desc,
            modes,
            statics,
            dynamics,
            last,
            span: self.span(n),
        })
    }

    fn modes(&self, n: Node) -> Res<Vec<PowerMode>> {
        let kids = self.children(n, &["power-mode"], &[])?;
        if kids.is_empty() {
            return Err(self.err(n, "<power-saving-modes> needs at least one <power-mode>"));
        }
        let mut modes: Vec<PowerMode> = Vec::new();
        for m in kids {
            let id = self.id_attr(m, "pid")?;
            if modes.iter().any(|x| x.id == id) {
                return Err(self.err(m, format!("a second power mode with pid=\"{id}\"")));
            }
            let k = self.children(
                m,
                &["name", "desc", "minimal-idle-time", "expected-input-power"],
                &["pid"],
            )?;
            let comment = m
                .children()
                .find(|c| !(c.is_text() && c.text().is_some_and(|t| t.trim().is_empty())))
                .filter(|c| c.is_comment())
                .and_then(|c| c.text())
                .map(|t| t.trim().to_string())
                .filter(|t| !t.is_empty());
            let name = self
                .opt_text(m, &k, "name")?
                .or(comment)
                .unwrap_or_else(|| format!("pid {id}"));
            self.opt_text(m, &k, "desc")?;
            let min_idle = self.decimal(m, &k, "minimal-idle-time", true)?;
            let power = match self.one(m, &k, "expected-input-power", false)? {
                Some(p) => {
                    let t = self.text(p)?;
                    let w = parse_decimal(&t, true).ok_or_else(|| {
                        self.err(p, format!("<expected-input-power> must be a non-negative decimal number, got `{t}`"))
                    })?;
                    Some(self.power_in_range(p, w)?)
                }
                None => None,
            };
            modes.push(PowerMode {
                id,
                name,
                min_idle,
                power,
                span: self.span(m),
            });
        }
        Ok(modes)
    }

    /// A duration pair `<min-duration>`, `<max-duration>` with min ≤ max.
    fn durations(&self, n: Node, k: &[Node]) -> Res<(f64, f64)> {
        let min = self.decimal(n, k, "min-duration", true)?;
        let max = self.decimal(n, k, "max-duration", true)?;
        if min > max {
            return Err(self.err(
                n,
                format!("min-duration {min} is longer than max-duration {max}"),
            ));
        }
        Ok((min, max))
    }

    fn new_aid<'a, 'i>(&self, n: Node<'a, 'i>, aids: &mut HashMap<u32, Node<'a, 'i>>) -> Res<u32> {
        let aid = self.id_attr(n, "aid")?;
        if aids.insert(aid, n).is_some() {
            return Err(self.err(n, format!("a second activity with aid=\"{aid}\"")));
        }
        Ok(aid)
    }

    fn static_activity<'a, 'i>(
        &self,
        n: Node<'a, 'i>,
        modes: &[PowerMode],
        aids: &mut HashMap<u32, Node<'a, 'i>>,
        points: &mut HashMap<u32, Node<'a, 'i>>,
    ) -> Res<(StaticActivity, bool)> {
        let id = self.new_aid(n, aids)?;
        let k = self.children(
            n,
            &["name", "desc", "min-duration", "max-duration", "locations"],
            &["aid", "last_in_cycle"],
        )?;
        let last = match n.attribute("last_in_cycle").map(str::trim) {
            None | Some("false") | Some("0") => false,
            Some("true") | Some("1") => true,
            Some(other) => {
                return Err(self.err(
                    n,
                    format!("last_in_cycle must be true or false, got `{other}`"),
                ));
            }
        };
        let name = self.opt_text(n, &k, "name")?;
        let desc = self.opt_text(n, &k, "desc")?;
        let (min, max) = self.durations(n, &k)?;
        let locs_el = self
            .one(n, &k, "locations", true)?
            .ok_or_else(|| self.err(n, "locations"))?;
        let mut locations: Vec<Location> = Vec::new();
        for l in self.children(locs_el, &["location"], &[])? {
            let lid = self.id_attr(l, "lid")?;
            if locations.iter().any(|x| x.id == lid) {
                return Err(self.err(
                    l,
                    format!("a second location with lid=\"{lid}\" in activity {id}"),
                ));
            }
            let lk = self.children(
                l,
                &["point", "location-dependent-power-consumption"],
                &["lid"],
            )?;
            let point_el = self
                .one(l, &lk, "point", true)?
                .ok_or_else(|| self.err(l, "point"))?;
            let point = u32::try_from(self.integer(l, &lk, "point")?)
                .map_err(|_| self.err(point_el, "<point> must be a non-negative whole number"))?;
            if points.insert(point, point_el).is_some() {
                return Err(self.err(
                    point_el,
                    format!("point {point} is the location of a second activity"),
                ));
            }
            let mut power: Vec<Option<f64>> = modes.iter().map(|m| m.power).collect();
            if let Some(c) = self.one(l, &lk, "location-dependent-power-consumption", false)? {
                self.consumption(c, modes, &mut power)?;
            }
            if let Some(m) = power.iter().position(Option::is_none) {
                return Err(self
                    .err(l, format!("no input power for power mode pid=\"{}\" at this location", modes[m].id))
                    .with_hint("give the mode an <expected-input-power>, or the location a <consumption> for it"));
            }
            locations.push(Location {
                id: lid,
                point,
                power,
                span: self.span(l),
            });
        }
        if locations.is_empty() {
            return Err(self.err(locs_el, "<locations> needs at least one <location>"));
        }
        Ok((
            StaticActivity {
                id,
                name,
                desc,
                min,
                max,
                locations,
                span: self.span(n),
            },
            last,
        ))
    }

    /// `w` when at most [`MAX_POWER`]; else an error at `n`.
    fn power_in_range(&self, n: Node, w: f64) -> Res<f64> {
        if w > MAX_POWER {
            return Err(self.err(
                n,
                format!("a power of {w:e} W, above the most cellc takes ({MAX_POWER:e} W)"),
            ));
        }
        Ok(w)
    }

    fn consumption(&self, n: Node, modes: &[PowerMode], power: &mut [Option<f64>]) -> Res<()> {
        let kids = self.children(n, &["consumption"], &[])?;
        let mut seen = Vec::new();
        for c in kids {
            self.children(c, &[], &["pid", "input_power"])?;
            let pid = self.id_attr(c, "pid")?;
            if seen.contains(&pid) {
                return Err(self.err(c, format!("a second consumption for pid=\"{pid}\"")));
            }
            seen.push(pid);
            let Some(m) = modes.iter().position(|m| m.id == pid) else {
                return Err(self.err(c, format!("the robot has no power mode pid=\"{pid}\"")));
            };
            let t = c
                .attribute("input_power")
                .ok_or_else(|| self.err(c, "<consumption> needs the attribute `input_power`"))?;
            let w = parse_decimal(t.trim(), true).ok_or_else(|| {
                self.err(
                    c,
                    format!("input_power must be a non-negative decimal number, got `{t}`"),
                )
            })?;
            power[m] = Some(self.power_in_range(c, w)?);
        }
        if seen.is_empty() {
            return Err(self.err(n, "it needs at least one <consumption>"));
        }
        Ok(())
    }

    fn dynamic_activity<'a, 'i>(
        &self,
        n: Node<'a, 'i>,
        statics: &[StaticActivity],
        aids: &mut HashMap<u32, Node<'a, 'i>>,
    ) -> Res<DynamicActivity> {
        let id = self.new_aid(n, aids)?;
        let k = self.children(n, &["name", "desc", "movements"], &["aid"])?;
        let name = self.opt_text(n, &k, "name")?;
        let desc = self.opt_text(n, &k, "desc")?;
        let mv_el = self
            .one(n, &k, "movements", true)?
            .ok_or_else(|| self.err(n, "movements"))?;
        let kids = self.children(mv_el, &["movement"], &["from_aid", "to_aid"])?;
        let by_aid = |attr: &str| -> Res<Option<usize>> {
            let Some(v) = mv_el.attribute(attr) else {
                return Ok(None);
            };
            let aid: u32 = v.trim().parse().map_err(|_| {
                self.err(
                    mv_el,
                    format!("{attr} must be a non-negative whole number, got `{v}`"),
                )
            })?;
            statics
                .iter()
                .position(|s| s.id == aid)
                .map(Some)
                .ok_or_else(|| {
                    self.err(
                        mv_el,
                        format!("{attr}=\"{aid}\" is no static activity of this robot"),
                    )
                })
        };
        let (mut from, mut to) = (by_aid("from_aid")?, by_aid("to_aid")?);
        let mut movements: Vec<Movement> = Vec::new();
        for m in kids {
            let mv = self.movement(m, statics, &mut from, &mut to)?;
            if movements.iter().any(|x| x.id == mv.id) {
                return Err(self.err(m, format!("a second movement with mid=\"{}\"", mv.id)));
            }
            movements.push(mv);
        }
        let (Some(from), Some(to)) = (from, to) else {
            return Err(self.err(mv_el, "<movements> needs at least one <movement>"));
        };
        Ok(DynamicActivity {
            id,
            name,
            desc,
            from,
            to,
            movements,
            span: self.span(n),
        })
    }

    /// A movement; its points must be locations of the activity's `from` and `to` static
    /// activities, which it fixes when they are not known yet.
    fn movement(
        &self,
        n: Node,
        statics: &[StaticActivity],
        from: &mut Option<usize>,
        to: &mut Option<usize>,
    ) -> Res<Movement> {
        let id = self.id_attr(n, "mid")?;
        let k = self.children(
            n,
            &[
                "from-point",
                "to-point",
                "min-duration",
                "max-duration",
                "energy-function",
            ],
            &["mid"],
        )?;
        let end = |name: &str, act: &mut Option<usize>| -> Res<usize> {
            let el = self
                .one(n, &k, name, true)?
                .ok_or_else(|| self.err(n, name))?;
            let p = self.integer(n, &k, name)?;
            let found = statics.iter().enumerate().find_map(|(i, s)| {
                let l = s.locations.iter().position(|l| i64::from(l.point) == p)?;
                Some((i, l))
            });
            let Some((i, l)) = found else {
                return Err(self.err(
                    el,
                    format!("point {p} is no location of this robot's static activities"),
                ));
            };
            match act {
                Some(a) if *a != i => Err(self.err(
                    el,
                    format!(
                        "point {p} belongs to activity {}, but this dynamic activity {} activity {}",
                        statics[i].id,
                        if name == "from-point" { "leaves" } else { "enters" },
                        statics[*a].id
                    ),
                )),
                _ => {
                    *act = Some(i);
                    Ok(l)
                }
            }
        };
        let from_loc = end("from-point", from)?;
        let to_loc = end("to-point", to)?;
        let (min, max) = self.durations(n, &k)?;
        let ef = self
            .one(n, &k, "energy-function", true)?
            .ok_or_else(|| self.err(n, "energy-function"))?;
        let energy = self.energy_function(ef, min, max)?;
        Ok(Movement {
            id,
            from_loc,
            to_loc,
            min,
            max,
            energy,
            span: self.span(n),
        })
    }

    /// `Σ coeff · d^degree`, finite and convex on `[min, max]` (the MILP's epigraph needs it).
    fn energy_function(&self, n: Node, min: f64, max: f64) -> Res<Vec<(i32, f64)>> {
        let mut terms: Vec<(i32, f64)> = Vec::new();
        for m in self.children(n, &["monomial"], &[])? {
            self.children(m, &[], &["degree", "coeff"])?;
            let deg = m.attribute("degree").unwrap_or("");
            let degree: i32 = deg
                .trim()
                .parse()
                .map_err(|_| self.err(m, format!("degree must be a whole number, got `{deg}`")))?;
            let c = m.attribute("coeff").unwrap_or("");
            let coeff = parse_decimal(c.trim(), false)
                .ok_or_else(|| self.err(m, format!("coeff must be a decimal number, got `{c}`")))?;
            if terms.iter().any(|t| t.0 == degree) {
                return Err(self.err(m, format!("a second monomial of degree {degree}")));
            }
            terms.push((degree, coeff));
        }
        if terms.is_empty() {
            return Err(self.err(n, "<energy-function> needs at least one <monomial>"));
        }
        match energy_fault(&terms, min, max) {
            None => {}
            Some(EnergyFault::NotFinite) => {
                return Err(self.err(
                    n,
                    format!("the energy function is not finite on [{min}, {max}] s"),
                ));
            }
            Some(EnergyFault::NotConvex(d)) => {
                return Err(self
                    .err(n, format!("the energy function is not convex on [{min}, {max}] s (at {d:.4} s)"))
                    .with_note("cellc's MILP takes a movement's energy as the epigraph of a convex piecewise-linear function"));
            }
            Some(EnergyFault::Degree(k)) => {
                return Err(self.err(
                    n,
                    format!(
                        "a monomial of degree {k}: degrees from {} to {} are accepted",
                        DEGREES.start(),
                        DEGREES.end()
                    ),
                ));
            }
            Some(EnergyFault::TooLarge(d)) => {
                return Err(self.err(
                    n,
                    format!(
                        "the energy function is {:e} J at {d} s, above the most a movement may \
                         take ({MAX_ENERGY:e} J)",
                        terms.iter().map(|&(k, c)| c * d.powi(k)).sum::<f64>()
                    ),
                ));
            }
            Some(EnergyFault::Negative(d)) => {
                return Err(self
                    .err(
                        n,
                        format!(
                            "the energy function is negative at {d:.4} s ({:.6} J): a movement \
                             cannot give energy back over its whole duration",
                            terms.iter().map(|&(k, c)| c * d.powi(k)).sum::<f64>()
                        ),
                    )
                    .with_note(
                        "energies in the dataset are per movement, in J, and never below 0",
                    ));
            }
        }
        Ok(terms)
    }

    /// Every location has a way in and a way out; movements are unique per pair of points.
    fn check_flow(
        &self,
        acts: Node,
        statics: &[StaticActivity],
        dynamics: &[DynamicActivity],
    ) -> Res<()> {
        let mut pairs: HashMap<(u32, u32), ()> = HashMap::new();
        for d in dynamics {
            for m in &d.movements {
                let key = (
                    statics[d.from].locations[m.from_loc].point,
                    statics[d.to].locations[m.to_loc].point,
                );
                if pairs.insert(key, ()).is_some() {
                    return Err(self.err(
                        acts,
                        format!("two movements from point {} to point {}", key.0, key.1),
                    ));
                }
            }
        }
        for (i, s) in statics.iter().enumerate() {
            for (l, loc) in s.locations.iter().enumerate() {
                let into = dynamics
                    .iter()
                    .any(|d| d.to == i && d.movements.iter().any(|m| m.to_loc == l));
                let out = dynamics
                    .iter()
                    .any(|d| d.from == i && d.movements.iter().any(|m| m.from_loc == l));
                if !(into && out) && s.locations.len() == 1 {
                    return Err(self.err(
                        acts,
                        format!(
                            "static activity {} has no movement {} point {}",
                            s.id,
                            if into { "leaving" } else { "entering" },
                            loc.point
                        ),
                    ));
                }
            }
        }
        Ok(())
    }
}
