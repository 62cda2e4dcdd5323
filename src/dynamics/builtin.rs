//! The built-in robot library: `puma560` and `ur10`, both as standard DH tables.
//!
//! In: a library name. Out: its [`SourceModel`]. Sources and the values chosen where nothing is
//! published are documented in `docs/dynamics.md`.

use std::f64::consts::FRAC_PI_2;

use super::{Drive, DynamicsError, GENERIC_DRIVE, Joint, JointLimits, SourceModel, chain};
use crate::model::{DhConvention, DhLink, JointKind};
use crate::span::Span;

/// The library model called `name`.
pub(crate) fn load(name: &str) -> Result<SourceModel, DynamicsError> {
    match name {
        "puma560" => puma560(),
        "ur10" => ur10(),
        _ => Err(DynamicsError::UnknownBuiltin {
            name: name.to_string(),
        }),
    }
}

fn row(d: f64, a: f64, alpha: f64, mass: f64, com: [f64; 3], inertia: [f64; 6]) -> DhLink {
    DhLink {
        kind: JointKind::Revolute,
        a,
        alpha,
        d,
        theta: 0.0,
        mass,
        com,
        inertia,
        span: Span::default(),
    }
}

fn diag(xx: f64, yy: f64, zz: f64) -> [f64; 6] {
    [xx, yy, zz, 0.0, 0.0, 0.0]
}

/// Puma 560: standard DH and link inertias of Armstrong, Khatib and Burdick (1986) as collected
/// by Corke and Armstrong-Hélouvry (1994), the table of `robots/README.md` of the shared data.
/// Joint side: rotor inertia `Jm G²`, viscous `B G²`, Coulomb `|G| (|Tc+| + |Tc-|) / 2`.
fn puma560() -> Result<SourceModel, DynamicsError> {
    let rows = [
        row(0.67183, 0.0, FRAC_PI_2, 0.0, [0.0; 3], diag(0.0, 0.35, 0.0)),
        row(
            0.0,
            0.4318,
            0.0,
            17.4,
            [-0.3638, 0.006, 0.2275],
            diag(0.13, 0.524, 0.539),
        ),
        row(
            0.15005,
            0.0203,
            -FRAC_PI_2,
            4.8,
            [-0.0203, -0.0141, 0.070],
            diag(0.066, 0.086, 0.0125),
        ),
        row(
            0.4318,
            0.0,
            FRAC_PI_2,
            0.82,
            [0.0, 0.019, 0.0],
            diag(1.8e-3, 1.3e-3, 1.8e-3),
        ),
        row(
            0.0,
            0.0,
            -FRAC_PI_2,
            0.34,
            [0.0; 3],
            diag(0.3e-3, 0.4e-3, 0.3e-3),
        ),
        row(
            0.0,
            0.0,
            0.0,
            0.09,
            [0.0, 0.0, 0.032],
            diag(0.15e-3, 0.15e-3, 0.04e-3),
        ),
    ];
    let (links, tool) = chain::dh_chain(DhConvention::Standard, &rows)?;
    // Motor side: rotor inertia Jm, gear G (signed as published), viscous B, Coulomb +/-.
    let jm = [200e-6, 200e-6, 200e-6, 33e-6, 33e-6, 33e-6];
    let gear: [f64; 6] = [-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686];
    let b = [1.48e-3, 0.817e-3, 1.38e-3, 71.2e-6, 82.6e-6, 36.7e-6];
    let tc = [
        (0.395, -0.435),
        (0.126, -0.071),
        (0.132, -0.105),
        (11.2e-3, -16.9e-3),
        (9.26e-3, -14.5e-3),
        (3.96e-3, -10.5e-3),
    ];
    // Electrical values (chosen; see docs/dynamics.md): K_T = 0.228 N·m/A is published for
    // joint 2; joints 1–3 share that motor type, the wrist motors are a smaller type.
    let resistance = [1.6, 1.6, 1.6, 1.2, 1.2, 1.2];
    let kt = [0.228, 0.228, 0.228, 0.076, 0.076, 0.076];
    // Joint limits (chosen; see docs/dynamics.md); positions from the catalogue.
    let position = crate::catalogue::builtin_position_limits("puma560").unwrap_or_default();
    let velocity = [8.0, 10.0, 10.0, 5.0, 5.0, 5.0];
    let torque = [97.6, 186.4, 89.4, 24.2, 20.1, 21.3];
    let joints = (0..6)
        .map(|i| {
            let g = gear[i].abs();
            let (tp, tn) = tc[i];
            Joint {
                name: format!("q{}", i + 1),
                kind: JointKind::Revolute,
                drive: Drive {
                    resistance: resistance[i],
                    torque_constant: kt[i],
                    back_emf: kt[i],
                    gear: g,
                    rotor_inertia: jm[i],
                },
                viscous: b[i] * g * g,
                coulomb: g * (f64::abs(tp) + f64::abs(tn)) / 2.0,
                limits: JointLimits {
                    position: position[i],
                    velocity: velocity[i],
                    acceleration: f64::INFINITY,
                    torque: torque[i],
                },
            }
        })
        .collect();
    Ok(SourceModel {
        joints,
        links,
        tool,
    })
}

/// Universal Robots UR10 (CB series): the DH table Universal Robots publishes (standard DH),
/// with the inertial data of ROS-Industrial's `ur10_robot.urdf` (BSD) transformed by hand into
/// the DH link frames (derivation in `docs/dynamics.md`). Because nothing here reads the URDF,
/// comparing this model with the URDF loader's is an independent check of both.
fn ur10() -> Result<SourceModel, DynamicsError> {
    // URDF cylinder inertias: `a` about the two transverse axes, `c` about the link's own axis.
    let (a1, c1) = (0.0314743125769, 0.021875625);
    let (a2, c2) = (0.421753803798, 0.036365625);
    let (a3, c3) = (0.111069694097, 0.010884375);
    let (a4, c4) = (0.0051082479567, 0.0055125);
    let (a6, c6) = (0.000526462289415, 0.000568125);
    let rows = [
        row(0.1273, 0.0, FRAC_PI_2, 7.778, [0.0; 3], diag(a1, c1, a1)),
        row(
            0.0,
            -0.612,
            0.0,
            12.93,
            [0.306, 0.0, 0.220941],
            diag(c2, a2, a2),
        ),
        row(
            0.0,
            -0.5723,
            0.0,
            3.87,
            [0.28615, 0.0, 0.049041],
            diag(c3, a3, a3),
        ),
        row(
            0.163941,
            0.0,
            FRAC_PI_2,
            1.96,
            [0.0, -0.1149, 0.0],
            diag(a4, a4, c4),
        ),
        row(
            0.1157,
            0.0,
            -FRAC_PI_2,
            1.96,
            [0.0, 0.1157, 0.0],
            diag(a4, c4, a4),
        ),
        row(
            0.0922,
            0.0,
            0.0,
            0.202,
            [0.0, 0.0, -0.0922],
            diag(a6, c6, a6),
        ),
    ];
    let (links, tool) = chain::dh_chain(DhConvention::Standard, &rows)?;
    let position = crate::catalogue::builtin_position_limits("ur10").unwrap_or_default();
    let velocity = [2.16, 2.16, 3.15, 3.2, 3.2, 3.2];
    let torque = [330.0, 330.0, 150.0, 54.0, 54.0, 54.0];
    let joints = (0..6)
        .map(|i| Joint {
            name: format!("q{}", i + 1),
            kind: JointKind::Revolute,
            drive: GENERIC_DRIVE,
            viscous: 0.0,
            coulomb: 0.0,
            limits: JointLimits {
                position: position[i],
                velocity: velocity[i],
                acceleration: f64::INFINITY,
                torque: torque[i],
            },
        })
        .collect();
    Ok(SourceModel {
        joints,
        links,
        tool,
    })
}
