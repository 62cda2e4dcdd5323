//! Physical units and dimensions.
//!
//! In: a unit expression as written (`N*m/A`, `deg/s^2`, `kg*m^2`, `%`). Out: a [`UnitValue`] —
//! the factor to SI and the [`Dim`]ension, an exponent vector over kg, m, s, A and rad. Angles
//! are a dimension of their own so that `deg` is never taken for a length; the few quantities
//! whose SI unit hides the radian (a back-emf constant in `V*s/rad` equals a torque constant in
//! `N*m/A`) accept both forms ([`Quantity::accepts`]).

use std::f64::consts::PI;
use std::fmt;

/// Exponents of kg, m, s, A and rad.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Dim(pub [i8; 5]);

impl Dim {
    /// Dimensionless.
    pub const ONE: Dim = Dim([0, 0, 0, 0, 0]);
    /// kg.
    pub const MASS: Dim = Dim([1, 0, 0, 0, 0]);
    /// m.
    pub const LENGTH: Dim = Dim([0, 1, 0, 0, 0]);
    /// s.
    pub const TIME: Dim = Dim([0, 0, 1, 0, 0]);
    /// A.
    pub const CURRENT: Dim = Dim([0, 0, 0, 1, 0]);
    /// rad.
    pub const ANGLE: Dim = Dim([0, 0, 0, 0, 1]);

    /// Product of dimensions.
    pub fn times(self, o: Dim) -> Dim {
        let mut r = self.0;
        for (a, b) in r.iter_mut().zip(o.0) {
            *a = a.saturating_add(b);
        }
        Dim(r)
    }

    /// `self^k`.
    pub fn pow(self, k: i8) -> Dim {
        let mut r = self.0;
        for a in &mut r {
            *a = a.saturating_mul(k);
        }
        Dim(r)
    }

    /// Quotient of dimensions.
    pub fn over(self, o: Dim) -> Dim {
        self.times(o.pow(-1))
    }
}

impl fmt::Display for Dim {
    /// Writes the dimension as SI base units, e.g. `kg*m^2/s^2`, or `1` when dimensionless.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let names = ["kg", "m", "s", "A", "rad"];
        let mut num = Vec::new();
        let mut den = Vec::new();
        for (n, &e) in names.iter().zip(self.0.iter()) {
            match e {
                0 => {}
                1 => num.push(n.to_string()),
                -1 => den.push(n.to_string()),
                e if e > 0 => num.push(format!("{n}^{e}")),
                e => den.push(format!("{n}^{}", -(e as i16))),
            }
        }
        let n = if num.is_empty() {
            "1".to_string()
        } else {
            num.join("*")
        };
        if den.is_empty() {
            write!(f, "{n}")
        } else {
            write!(f, "{n}/{}", den.join("/"))
        }
    }
}

/// A unit: multiply a number by `factor` to get SI; its dimension is `dim`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UnitValue {
    /// Factor to SI.
    pub factor: f64,
    /// Dimension.
    pub dim: Dim,
}

/// The named units: (symbol, factor to SI, dimension).
pub const UNITS: &[(&str, f64, Dim)] = &[
    ("s", 1.0, Dim::TIME),
    ("ms", 1e-3, Dim::TIME),
    ("min", 60.0, Dim::TIME),
    ("h", 3600.0, Dim::TIME),
    ("rad", 1.0, Dim::ANGLE),
    ("deg", PI / 180.0, Dim::ANGLE),
    ("rev", 2.0 * PI, Dim::ANGLE),
    ("m", 1.0, Dim::LENGTH),
    ("cm", 1e-2, Dim::LENGTH),
    ("mm", 1e-3, Dim::LENGTH),
    ("kg", 1.0, Dim::MASS),
    ("g", 1e-3, Dim::MASS),
    ("A", 1.0, Dim::CURRENT),
    ("mA", 1e-3, Dim::CURRENT),
    ("N", 1.0, Dim([1, 1, -2, 0, 0])),
    ("J", 1.0, Dim([1, 2, -2, 0, 0])),
    ("kJ", 1e3, Dim([1, 2, -2, 0, 0])),
    ("Wh", 3600.0, Dim([1, 2, -2, 0, 0])),
    ("W", 1.0, Dim([1, 2, -3, 0, 0])),
    ("kW", 1e3, Dim([1, 2, -3, 0, 0])),
    ("V", 1.0, Dim([1, 2, -3, -1, 0])),
    ("ohm", 1.0, Dim([1, 2, -3, -2, 0])),
    ("mohm", 1e-3, Dim([1, 2, -3, -2, 0])),
    ("%", 0.01, Dim::ONE),
];

/// Why a unit expression is not valid.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UnitError {
    /// A symbol that is not in [`UNITS`]; `at` is its byte offset in the expression.
    #[error("unknown unit `{name}`")]
    Unknown {
        /// The symbol.
        name: String,
        /// Byte offset in the expression.
        at: usize,
        /// A close symbol, if any.
        suggestion: Option<&'static str>,
    },
    /// `%` combined with other units.
    #[error("`%` cannot be combined with other units")]
    PercentInProduct,
    /// An exponent that is not a small integer.
    #[error("a unit exponent must be an integer from -9 to 9")]
    BadExponent {
        /// Byte offset in the expression.
        at: usize,
    },
    /// A product of units whose factor to SI is outside [`FACTOR_RANGE`].
    #[error("this unit is {factor:e} in SI units, outside 1e-100..1e100")]
    FactorOutOfRange {
        /// The factor.
        factor: f64,
    },
}

/// The factors to SI a unit expression may have: `ms^-9*h^9*...` cannot overflow.
pub const FACTOR_RANGE: (f64, f64) = (1e-100, 1e100);

/// Parses a unit expression: symbols joined by `*` and `/`, each with an optional integer
/// exponent `^k`; `/` applies to the next symbol only (`J/s/m` is J·s⁻¹·m⁻¹).
pub fn parse_unit(text: &str) -> Result<UnitValue, UnitError> {
    if text == "%" {
        return Ok(UnitValue {
            factor: 0.01,
            dim: Dim::ONE,
        });
    }
    let mut factor = 1.0;
    let mut dim = Dim::ONE;
    let mut divide = false;
    let mut pos = 0;
    for piece in split_keep(text) {
        let (sym, op) = piece;
        let start = pos;
        pos += sym.len() + op.map_or(0, |_| 1);
        let (name, exp) = match sym.split_once('^') {
            Some((n, e)) => {
                let k: i8 = e.parse().ok().filter(|k: &i8| (-9..=9).contains(k)).ok_or(
                    UnitError::BadExponent {
                        at: start + n.len() + 1,
                    },
                )?;
                (n, k)
            }
            None => (sym, 1),
        };
        if name == "%" {
            return Err(UnitError::PercentInProduct);
        }
        let Some(&(_, f, d)) = UNITS.iter().find(|(n, _, _)| *n == name) else {
            let suggestion = suggest(name);
            return Err(UnitError::Unknown {
                name: name.to_string(),
                at: start,
                suggestion,
            });
        };
        let k = if divide { -exp } else { exp };
        factor *= f.powi(k as i32);
        dim = dim.times(d.pow(k));
        divide = op == Some('/');
    }
    if !(FACTOR_RANGE.0..=FACTOR_RANGE.1).contains(&factor) {
        return Err(UnitError::FactorOutOfRange { factor });
    }
    Ok(UnitValue { factor, dim })
}

/// Splits `a*b/c` into `[("a", Some('*')), ("b", Some('/')), ("c", None)]`.
fn split_keep(text: &str) -> Vec<(&str, Option<char>)> {
    let mut out = Vec::new();
    let mut start = 0;
    for (i, c) in text.char_indices() {
        if c == '*' || c == '/' {
            out.push((&text[start..i], Some(c)));
            start = i + 1;
        }
    }
    out.push((&text[start..], None));
    out
}

fn suggest(name: &str) -> Option<&'static str> {
    let aliases: &[(&str, &str)] = &[
        ("Nm", "N*m"),
        ("sec", "s"),
        ("secs", "s"),
        ("degree", "deg"),
        ("degrees", "deg"),
        ("Ohm", "ohm"),
        ("kgm2", "kg*m^2"),
        ("Vs", "V*s"),
        ("d", "s"),
    ];
    if let Some((_, s)) = aliases.iter().find(|(a, _)| *a == name) {
        return Some(s);
    }
    crate::diagnostic::closest(name, UNITS.iter().map(|u| u.0))
}

/// What a literal is expected to measure; each accepts one or more dimensions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// A pure number (gear ratio, count, percentage).
    Dimensionless,
    /// s.
    Time,
    /// rad (an angle only).
    Angle,
    /// m.
    Length,
    /// kg.
    Mass,
    /// W.
    Power,
    /// J.
    Energy,
    /// A joint value: rad, or m for a prismatic joint.
    JointPosition,
    /// rad/s or m/s.
    JointVelocity,
    /// rad/s² or m/s².
    JointAcceleration,
    /// N·m or N.
    JointTorque,
    /// m/s².
    LinearAcceleration,
    /// ohm.
    Resistance,
    /// N·m/A (also V·s/rad).
    TorqueConstant,
    /// V·s/rad (also N·m/A).
    BackEmf,
    /// kg·m².
    Inertia,
    /// N·m·s/rad (also N·m·s, or N·s/m for a prismatic joint).
    Viscous,
}

impl Quantity {
    /// The dimensions a literal of this quantity may have.
    pub fn accepts(self) -> &'static [Dim] {
        const TORQUE: Dim = Dim([1, 2, -2, 0, 0]);
        match self {
            Quantity::Dimensionless => &[Dim::ONE],
            Quantity::Time => &[Dim::TIME],
            Quantity::Angle => &[Dim::ANGLE],
            Quantity::Length => &[Dim::LENGTH],
            Quantity::Mass => &[Dim::MASS],
            Quantity::Power => &[Dim([1, 2, -3, 0, 0])],
            Quantity::Energy => &[TORQUE],
            Quantity::JointPosition => &[Dim::ANGLE, Dim::LENGTH],
            Quantity::JointVelocity => &[Dim([0, 0, -1, 0, 1]), Dim([0, 1, -1, 0, 0])],
            Quantity::JointAcceleration => &[Dim([0, 0, -2, 0, 1]), Dim([0, 1, -2, 0, 0])],
            Quantity::JointTorque => &[TORQUE, Dim([1, 1, -2, 0, 0]), Dim([1, 2, -2, 0, -1])],
            Quantity::LinearAcceleration => &[Dim([0, 1, -2, 0, 0])],
            Quantity::Resistance => &[Dim([1, 2, -3, -2, 0])],
            Quantity::TorqueConstant | Quantity::BackEmf => {
                &[Dim([1, 2, -2, -1, 0]), Dim([1, 2, -2, -1, -1])]
            }
            Quantity::Inertia => &[Dim([1, 2, 0, 0, 0]), Dim([1, 2, 0, 0, -2])],
            Quantity::Viscous => &[
                Dim([1, 2, -1, 0, -1]),
                Dim([1, 2, -1, 0, 0]),
                Dim([1, 0, -1, 0, 0]),
            ],
        }
    }

    /// What the quantity is, with an example unit, for messages.
    pub fn describe(self) -> &'static str {
        match self {
            Quantity::Dimensionless => "a plain number",
            Quantity::Time => "a time (s, ms, min)",
            Quantity::Angle => "an angle (deg, rad)",
            Quantity::Length => "a length (m, mm)",
            Quantity::Mass => "a mass (kg, g)",
            Quantity::Power => "a power (W, kW)",
            Quantity::Energy => "an energy (J, kJ)",
            Quantity::JointPosition => "a joint position (deg, rad; m, mm for a prismatic joint)",
            Quantity::JointVelocity => "a joint velocity (deg/s, rad/s; m/s)",
            Quantity::JointAcceleration => "a joint acceleration (deg/s^2, rad/s^2; m/s^2)",
            Quantity::JointTorque => "a torque (N*m; N for a prismatic joint)",
            Quantity::LinearAcceleration => "an acceleration (m/s^2)",
            Quantity::Resistance => "a resistance (ohm)",
            Quantity::TorqueConstant => "a torque constant (N*m/A)",
            Quantity::BackEmf => "a back-emf constant (V*s/rad)",
            Quantity::Inertia => "an inertia (kg*m^2)",
            Quantity::Viscous => "a viscous friction coefficient (N*m*s/rad; N*s/m)",
        }
    }

    /// A unit to suggest when none was written.
    pub fn example_unit(self) -> &'static str {
        match self {
            Quantity::Dimensionless => "",
            Quantity::Time => "s",
            Quantity::Angle | Quantity::JointPosition => "deg",
            Quantity::Length => "m",
            Quantity::Mass => "kg",
            Quantity::Power => "W",
            Quantity::Energy => "J",
            Quantity::JointVelocity => "deg/s",
            Quantity::JointAcceleration => "deg/s^2",
            Quantity::JointTorque => "N*m",
            Quantity::LinearAcceleration => "m/s^2",
            Quantity::Resistance => "ohm",
            Quantity::TorqueConstant => "N*m/A",
            Quantity::BackEmf => "V*s/rad",
            Quantity::Inertia => "kg*m^2",
            Quantity::Viscous => "N*m*s/rad",
        }
    }
}

/// Parses a duration or period as the command line and the Python package take it: `4ms`,
/// `0.004 s`, `250us` or a bare number of seconds; positive and finite.
pub fn parse_period(text: &str) -> Result<f64, String> {
    let t = text.trim();
    // The unit is the trailing run of letters (`1e-3s`: the `e` belongs to the number).
    let split = t
        .char_indices()
        .rev()
        .take_while(|(_, c)| c.is_alphabetic())
        .last()
        .map_or(t.len(), |(i, _)| i);
    let (num, unit) = t.split_at(split);
    let value: f64 = num
        .trim()
        .parse()
        .map_err(|_| format!("`{text}` is not a period (try `4ms`)"))?;
    let factor = match unit.trim() {
        "" | "s" => 1.0,
        "ms" => 1e-3,
        "us" | "µs" => 1e-6,
        other => {
            return Err(format!(
                "unknown time unit `{other}` in `{text}` (use s, ms or us)"
            ));
        }
    };
    let p = value * factor;
    if p.is_finite() && p > 0.0 {
        Ok(p)
    } else {
        Err(format!("the period must be positive, got `{text}`"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs().max(1.0)
    }

    #[test]
    fn degrees_per_second_squared() {
        let u = parse_unit("deg/s^2").unwrap();
        assert!(close(u.factor, PI / 180.0));
        assert_eq!(u.dim, Dim([0, 0, -2, 0, 1]));
    }

    #[test]
    fn torque_constant_and_back_emf_agree_in_si() {
        // 1 V*s = 1 (kg m^2 s^-3 A^-1) s = 1 N*m/A: both accepted as either constant.
        let kt = parse_unit("N*m/A").unwrap();
        let kv = parse_unit("V*s/rad").unwrap();
        assert!(close(kt.factor, 1.0) && close(kv.factor, 1.0));
        assert!(Quantity::BackEmf.accepts().contains(&kt.dim));
        assert!(Quantity::TorqueConstant.accepts().contains(&kv.dim));
    }

    #[test]
    fn compound_and_prefixed() {
        let u = parse_unit("kJ").unwrap();
        assert!(close(u.factor, 1000.0));
        let u = parse_unit("kg*mm^2").unwrap();
        assert!(close(u.factor, 1e-6));
        assert_eq!(u.dim, Dim([1, 2, 0, 0, 0]));
        let u = parse_unit("N*m*s/rad").unwrap();
        assert!(Quantity::Viscous.accepts().contains(&u.dim));
        let u = parse_unit("min").unwrap();
        assert!(close(u.factor, 60.0));
        // J*s^-1 is a watt.
        let u = parse_unit("J*s^-1").unwrap();
        assert_eq!(u.dim, Quantity::Power.accepts()[0]);
    }

    #[test]
    fn errors() {
        assert!(matches!(
            parse_unit("N*mm/Amp"),
            Err(UnitError::Unknown { ref name, at: 5, .. }) if name == "Amp"
        ));
        assert_eq!(parse_unit("%*min"), Err(UnitError::PercentInProduct));
        assert!(matches!(
            parse_unit("m^99"),
            Err(UnitError::BadExponent { .. })
        ));
        match parse_unit("Nm") {
            Err(UnitError::Unknown { suggestion, .. }) => assert_eq!(suggestion, Some("N*m")),
            other => panic!("unexpected {other:?}"),
        }
    }

    #[test]
    fn dimension_display() {
        assert_eq!(parse_unit("N*m/A").unwrap().dim.to_string(), "kg*m^2/s^2/A");
        assert_eq!(Dim::ONE.to_string(), "1");
    }
}
