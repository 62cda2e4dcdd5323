//! Motor power and energy (paper eq. 6–8).
//!
//! In: joint-side torques and velocities, the joints' [`Drive`]s. Out: electrical power per
//! joint ([`joint_power`], eq. 7), the robot's input power under a regeneration model
//! ([`total_power`]), the holding power at a pose ([`holding_power`]) and the energy of a
//! sampled motion by trapezoidal quadrature of eq. 8 ([`motion_energy`], [`EnergyByRegen`]).
//!
//! [`MotionPower`] is the one per-sample loop of a sampled motion (RNEA → eq. 7 per joint →
//! eq. 8 by [`EnergyIntegrator`], the one trapezoidal rule): [`motion_energy`], the trajectory
//! export (`trajectory::export::evaluate`) and `cellc dynamics` all run it.

use std::fmt;

use crate::dynamics::{self, Data, Drive, RobotModel};
use crate::model::Regeneration;

mod csv;

pub use csv::{CsvError, Evaluation, evaluate_csv};

/// Electrical input power of one joint's motor, W (paper eq. 7):
/// `P = R / (K_T² K_R²) T² + (K_V / K_T) T q'`, with `T` the joint-side torque (N·m) and `q'` the
/// joint velocity (rad/s). Negative when the motor brakes and regenerates.
#[inline]
pub fn joint_power(drive: &Drive, tau: f64, qd: f64) -> f64 {
    let kt = drive.torque_constant;
    let kr = drive.gear;
    // Eq. 6: I = T / (K_T K_R), V = R I + K_V K_R q'; eq. 7: P = V I.
    drive.resistance / (kt * kt * kr * kr) * tau * tau + drive.back_emf / kt * tau * qd
}

/// The robot's input power from its joints' powers, W, under a regeneration model:
/// `Full` = `sum P_i`; `Bus` = `max(sum P_i, 0)`; `None` = `sum max(P_i, 0)`. A NaN power
/// stays NaN (`f64::max` would make it 0 W).
pub fn total_power(joint_powers: &[f64], regen: Regeneration) -> f64 {
    let clamp = |p: f64| if p < 0.0 { 0.0 } else { p };
    match regen {
        Regeneration::Full => joint_powers.iter().sum(),
        Regeneration::Bus => clamp(joint_powers.iter().sum::<f64>()),
        Regeneration::None => joint_powers.iter().map(|&p| clamp(p)).sum(),
    }
}

/// Power to hold the robot at rest at pose `q` (length dof) with the motors on, W:
/// `sum_i R_i G_i(q)² / (K_T,i² K_R,i²)` (eq. 7 with q' = 0; friction is zero at rest).
pub fn holding_power(m: &RobotModel, d: &mut Data, q: &[f64]) -> f64 {
    let mut g = d.take_scratch();
    dynamics::gravity(m, d, q, &mut g);
    let p = m
        .joints
        .iter()
        .zip(&g)
        .map(|(j, &t)| joint_power(&j.drive, t, 0.0))
        .sum();
    d.put_scratch(g);
    p
}

/// Energy of one motion under each regeneration model, J.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EnergyByRegen {
    /// Every joint's recovered energy credited.
    pub full: f64,
    /// Shared DC bus: negative total power is burnt.
    pub bus: f64,
    /// Nothing recovered.
    pub none: f64,
}

impl EnergyByRegen {
    /// The energy under one model.
    pub fn get(&self, regen: Regeneration) -> f64 {
        match regen {
            Regeneration::Full => self.full,
            Regeneration::Bus => self.bus,
            Regeneration::None => self.none,
        }
    }
}

/// Trapezoidal integration of eq. 8 over samples, one regeneration model at a time.
/// Feed samples in time order with [`EnergyIntegrator::push`]; read [`EnergyIntegrator::energy`].
#[derive(Debug, Clone, Default)]
pub struct EnergyIntegrator {
    last: Option<(f64, [f64; 3])>,
    energy: EnergyByRegen,
}

impl EnergyIntegrator {
    /// An empty integral.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds the sample at time `t` (s) with the joints' powers `p` (W). Returns the three total
    /// powers `[full, bus, none]` of this sample.
    pub fn push(&mut self, t: f64, p: &[f64]) -> [f64; 3] {
        let now = [
            total_power(p, Regeneration::Full),
            total_power(p, Regeneration::Bus),
            total_power(p, Regeneration::None),
        ];
        if let Some((t0, prev)) = self.last {
            let h = t - t0;
            self.energy.full += 0.5 * h * (prev[0] + now[0]);
            self.energy.bus += 0.5 * h * (prev[1] + now[1]);
            self.energy.none += 0.5 * h * (prev[2] + now[2]);
        }
        self.last = Some((t, now));
        now
    }

    /// The energy so far, J.
    pub fn energy(&self) -> EnergyByRegen {
        self.energy
    }
}

/// The total power of one sample under `regen`, from the `[full, bus, none]` totals that
/// [`EnergyIntegrator::push`] returns.
pub fn pick(totals: [f64; 3], regen: Regeneration) -> f64 {
    match regen {
        Regeneration::Full => totals[0],
        Regeneration::Bus => totals[1],
        Regeneration::None => totals[2],
    }
}

/// A sampled motion, one sample at a time: joint torques by RNEA, each motor's power (eq. 7)
/// and the running energy under every regeneration model (eq. 8, trapezoidal rule). Feed the
/// samples in time order with [`MotionPower::push`]; after each, [`MotionPower::torques`] and
/// [`MotionPower::powers`] hold that sample's values.
#[derive(Debug, Clone)]
pub struct MotionPower {
    tau: Vec<f64>,
    power: Vec<f64>,
    integ: EnergyIntegrator,
}

impl MotionPower {
    /// An empty motion for a robot of `dof` joints.
    pub fn new(dof: usize) -> Self {
        MotionPower {
            tau: vec![0.0; dof],
            power: vec![0.0; dof],
            integ: EnergyIntegrator::new(),
        }
    }

    /// Adds the sample at time `t` (s) with positions, velocities and accelerations (each of
    /// length dof). Returns its total powers `[full, bus, none]`, W (see [`pick`]).
    pub fn push(
        &mut self,
        m: &RobotModel,
        d: &mut Data,
        t: f64,
        q: &[f64],
        qd: &[f64],
        qdd: &[f64],
    ) -> [f64; 3] {
        dynamics::rnea(m, d, q, qd, qdd, &mut self.tau);
        for (((pi, j), &ti), &vi) in self.power.iter_mut().zip(&m.joints).zip(&self.tau).zip(qd) {
            *pi = joint_power(&j.drive, ti, vi);
        }
        self.integ.push(t, &self.power)
    }

    /// The last sample's joint torques, N·m (N for prismatic joints).
    pub fn torques(&self) -> &[f64] {
        &self.tau
    }

    /// The last sample's joint powers, W.
    pub fn powers(&self) -> &[f64] {
        &self.power
    }

    /// The energy so far, J.
    pub fn energy(&self) -> EnergyByRegen {
        self.integ.energy()
    }
}

/// Why a sampled motion could not be integrated.
#[derive(Debug, Clone, PartialEq)]
pub enum MotionError {
    /// A sample row has the wrong length.
    Length {
        /// Sample index, 0-based.
        sample: usize,
        /// The robot's dof.
        expected: usize,
        /// Length found.
        found: usize,
    },
    /// Times not strictly increasing or not finite.
    Time {
        /// Sample index, 0-based.
        sample: usize,
    },
}

impl fmt::Display for MotionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MotionError::Length {
                sample,
                expected,
                found,
            } => write!(
                f,
                "sample {} has {found} joint values, expected {expected}",
                sample + 1
            ),
            MotionError::Time { sample } => write!(
                f,
                "time of sample {} is not finite or not after the previous one",
                sample + 1
            ),
        }
    }
}

impl std::error::Error for MotionError {}

/// The energy of a sampled motion (eq. 8 by the trapezoidal rule): times `t` (s, strictly
/// increasing) and per sample positions, velocities and accelerations (each of length dof).
pub fn motion_energy(
    m: &RobotModel,
    d: &mut Data,
    t: &[f64],
    q: &[Vec<f64>],
    qd: &[Vec<f64>],
    qdd: &[Vec<f64>],
) -> Result<EnergyByRegen, MotionError> {
    let n = m.dof();
    let mut motion = MotionPower::new(n);
    let mut prev = f64::NEG_INFINITY;
    for (k, (((&tk, qk), qdk), qddk)) in t.iter().zip(q).zip(qd).zip(qdd).enumerate() {
        for row in [qk, qdk, qddk] {
            if row.len() != n {
                return Err(MotionError::Length {
                    sample: k,
                    expected: n,
                    found: row.len(),
                });
            }
        }
        if !(tk.is_finite() && tk > prev) {
            return Err(MotionError::Time { sample: k });
        }
        prev = tk;
        motion.push(m, d, tk, qk, qdk, qddk);
    }
    Ok(motion.energy())
}
