//! Dynamics and energy against independent facts: a published check value, identities
//! (M q'' + h = RNEA, path projection = RNEA), conservation of energy, closed forms, and two
//! independent descriptions of the same arm (UR10 as DH versus its URDF).

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

use cellc::EnergyIntegrator;
use cellc::Span;
use cellc::model::{
    self, DhConvention, DhLink, JointKind, Payload, PerJoint, Regeneration, RobotSource,
};
use cellc::{
    Data, DynamicsError, PathCoefficients, RobotModel, gravity, mass_matrix, project, rnea,
};
use nalgebra::DMatrix;

fn robot(source: RobotSource) -> model::Robot {
    model::Robot::new("r", source, None, Span::default())
}

fn builtin(name: &str) -> model::Robot {
    robot(RobotSource::Builtin { name: name.into() })
}

fn puma() -> RobotModel {
    RobotModel::from_robot(&builtin("puma560")).expect("puma560 loads")
}

fn frictionless(mut r: model::Robot) -> model::Robot {
    r.friction.viscous = Some(PerJoint::All(0.0));
    r.friction.coulomb = Some(PerJoint::All(0.0));
    r
}

fn urdf(file: &str, base: &str, tip: &str) -> model::Robot {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("robots")
        .join(file);
    robot(RobotSource::Urdf {
        written: format!("robots/{file}"),
        path,
        base: base.into(),
        tip: tip.into(),
        text: None,
    })
}

/// A deterministic pseudo-random sequence in [-1, 1) (xorshift), so tests need no crate.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 52) as f64 - 1.0
    }
    fn vec(&mut self, n: usize, scale: f64) -> Vec<f64> {
        (0..n).map(|_| scale * self.next()).collect()
    }
}

fn assert_close(what: &str, got: &[f64], want: &[f64], abs: f64, rel: f64) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    for (i, (g, w)) in got.iter().zip(want).enumerate() {
        let tol = abs + rel * w.abs();
        assert!(
            (g - w).abs() <= tol,
            "{what}[{i}]: got {g}, want {w} (tol {tol})"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Published check value.

/// Corke & Armstrong-Hélouvry's Puma 560 gravity load at qn (robots/README.md of the shared
/// data): [0, 31.6399, 6.0351, 0, 0.0283, 0] N·m. The published figures have 4 decimals, so the
/// tolerance is 5e-5 N·m absolute (half a unit in the last place).
#[test]
fn puma_gravity_check_value() {
    let m = puma();
    let mut d = Data::new(&m);
    let q = [0.0, FRAC_PI_4, PI, 0.0, FRAC_PI_4, 0.0];
    let mut g = [0.0; 6];
    gravity(&m, &mut d, &q, &mut g);
    assert_close(
        "G(qn)",
        &g,
        &[0.0, 31.6399, 6.0351, 0.0, 0.0283, 0.0],
        5e-5,
        0.0,
    );
    // RNEA at rest equals the gravity load (friction is zero at rest: sign(0) = 0).
    let mut tau = [0.0; 6];
    rnea(&m, &mut d, &q, &[0.0; 6], &[0.0; 6], &mut tau);
    assert_close("rnea at rest", &tau, &g, 1e-12, 0.0);
}

/// Joint-side friction and armature follow the README's conversion from motor-side values.
#[test]
fn puma_joint_side_conversion() {
    let m = puma();
    let g1: f64 = 62.6111;
    assert!(
        (m.joints[0].drive.gear - g1).abs() < 1e-12,
        "gear magnitude"
    );
    assert!((m.joints[0].viscous - 1.48e-3 * g1 * g1).abs() < 1e-9);
    assert!((m.joints[0].coulomb - g1 * (0.395 + 0.435) / 2.0).abs() < 1e-9);
    // The armature adds Jm G² to the diagonal of the mass matrix only.
    let mut d = Data::new(&m);
    let mut with = DMatrix::zeros(6, 6);
    mass_matrix(&m, &mut d, &[0.1; 6], &mut with);
    let mut r = builtin("puma560");
    r.drives.rotor_inertia = Some(PerJoint::All(0.0));
    let bare = RobotModel::from_robot(&r).unwrap();
    let mut without = DMatrix::zeros(6, 6);
    mass_matrix(&bare, &mut Data::new(&bare), &[0.1; 6], &mut without);
    let diff = with - without;
    for i in 0..6 {
        for j in 0..6 {
            let want = if i == j {
                m.joints[i].drive.rotor_inertia * m.joints[i].drive.gear.powi(2)
            } else {
                0.0
            };
            assert!((diff[(i, j)] - want).abs() < 1e-12, "armature ({i},{j})");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Identities.

fn models_under_test() -> Vec<(String, RobotModel)> {
    let mut out = vec![
        ("puma560".to_string(), puma()),
        (
            "ur10".to_string(),
            RobotModel::from_robot(&builtin("ur10")).unwrap(),
        ),
        (
            "ur10.urdf".to_string(),
            RobotModel::from_robot(&urdf("ur10_robot.urdf", "base_link", "ee_link")).unwrap(),
        ),
        ("mixed dh".to_string(), mixed_dh(DhConvention::Modified)),
        (
            "ur5.urdf".to_string(),
            RobotModel::from_robot(&urdf("ur5_robot.urdf", "base_link", "tool0")).unwrap(),
        ),
    ];
    let mut with_load = builtin("puma560");
    with_load.payload = Some(Payload {
        mass: 2.5,
        com: [0.01, -0.02, 0.06],
        inertia: Some([0.01, 0.02, 0.015, 0.001, -0.002, 0.0005]),
        span: Span::default(),
    });
    out.push((
        "puma560 + payload".into(),
        RobotModel::from_robot(&with_load).unwrap(),
    ));
    out
}

/// A 4-joint DH arm with a prismatic joint and off-diagonal inertias.
fn mixed_dh(convention: DhConvention) -> RobotModel {
    let row = |kind, a, alpha, d, theta, mass, com, inertia| DhLink {
        kind,
        a,
        alpha,
        d,
        theta,
        mass,
        com,
        inertia,
        span: Span::default(),
    };
    let links = vec![
        row(
            JointKind::Revolute,
            0.1,
            FRAC_PI_2,
            0.3,
            0.2,
            3.0,
            [0.01, 0.02, -0.05],
            [0.05, 0.04, 0.03, 0.001, 0.002, -0.001],
        ),
        row(
            JointKind::Prismatic,
            0.05,
            -FRAC_PI_2,
            0.1,
            0.3,
            2.0,
            [0.0, 0.03, 0.1],
            [0.02, 0.02, 0.01, 0.0, 0.001, 0.0],
        ),
        row(
            JointKind::Revolute,
            0.4,
            0.3,
            0.0,
            -0.4,
            1.5,
            [-0.2, 0.0, 0.01],
            [0.01, 0.03, 0.03, 0.0, 0.0, 0.002],
        ),
        row(
            JointKind::Revolute,
            0.0,
            -0.7,
            0.08,
            0.0,
            0.5,
            [0.0, 0.01, 0.02],
            [0.001, 0.002, 0.0015, 0.0, 0.0, 0.0],
        ),
    ];
    let mut r = robot(RobotSource::Dh { convention, links });
    r.gravity = [0.5, -1.0, -9.7];
    r.friction.viscous = Some(PerJoint::Each(vec![0.3, 2.0, 0.1, 0.05]));
    r.friction.coulomb = Some(PerJoint::Each(vec![1.0, 5.0, 0.5, 0.2]));
    r.drives.rotor_inertia = Some(PerJoint::All(2e-5));
    RobotModel::from_robot(&r).unwrap()
}

/// RNEA(q, q', q'') = M(q) q'' + h(q, q') with h = RNEA(q, q', 0): the mass matrix (built
/// column by column from unit accelerations without gravity) reproduces the full recursion at
/// random states. Tolerance 1e-9 relative + 1e-10 N·m absolute (rounding only).
#[test]
fn mass_matrix_times_acceleration_plus_bias_is_rnea() {
    let mut rng = Rng(0x9e3779b97f4a7c15);
    for (name, m) in models_under_test() {
        let n = m.dof();
        let mut d = Data::new(&m);
        let mut mm = DMatrix::zeros(n, n);
        for _ in 0..20 {
            let q = rng.vec(n, 3.0);
            let qd = rng.vec(n, 2.0);
            let qdd = rng.vec(n, 5.0);
            let mut tau = vec![0.0; n];
            let mut h = vec![0.0; n];
            rnea(&m, &mut d, &q, &qd, &qdd, &mut tau);
            cellc::bias(&m, &mut d, &q, &qd, &mut h);
            mass_matrix(&m, &mut d, &q, &mut mm);
            let want: Vec<f64> = (0..n)
                .map(|i| h[i] + (0..n).map(|j| mm[(i, j)] * qdd[j]).sum::<f64>())
                .collect();
            assert_close(&format!("{name}: M q'' + h"), &tau, &want, 1e-10, 1e-9);
        }
    }
}

/// M(q) is symmetric (to 1e-12 of its largest entry) and positive definite (Cholesky succeeds,
/// smallest eigenvalue > 0) at random poses.
#[test]
fn mass_matrix_is_symmetric_positive_definite() {
    let mut rng = Rng(12345);
    for (name, m) in models_under_test() {
        let n = m.dof();
        let mut d = Data::new(&m);
        let mut mm = DMatrix::zeros(n, n);
        for _ in 0..20 {
            let q = rng.vec(n, PI);
            mass_matrix(&m, &mut d, &q, &mut mm);
            let scale = mm.amax();
            let asym = (&mm - mm.transpose()).amax();
            assert!(asym <= 1e-12 * scale, "{name}: asymmetry {asym}");
            let sym = (&mm + mm.transpose()) * 0.5;
            let eig = sym.clone().symmetric_eigen().eigenvalues.min();
            assert!(eig > 0.0, "{name}: smallest eigenvalue {eig}");
            assert!(sym.cholesky().is_some(), "{name}: Cholesky");
        }
    }
}

/// The path-projected coefficients reproduce RNEA for any p_dot > 0 and p_ddot: for a path
/// q(p) with q' and q'', torque(q, q' p_dot, q' p_ddot + q'' p_dot²) =
/// a p_ddot + b p_dot² + c p_dot + g + coulomb. Friction and armature included.
/// Tolerance 1e-9 relative + 1e-10 N·m absolute.
#[test]
fn path_projection_reproduces_rnea() {
    let mut rng = Rng(777);
    for (name, m) in models_under_test() {
        let n = m.dof();
        let mut d = Data::new(&m);
        let mut pc = PathCoefficients::new(n);
        for _ in 0..20 {
            let q = rng.vec(n, 3.0);
            let dq = rng.vec(n, 1.5);
            let ddq = rng.vec(n, 4.0);
            project(&m, &mut d, &q, &dq, &ddq, &mut pc);
            for _ in 0..5 {
                let pd = 0.05 + 2.0 * (rng.next() + 1.0);
                let pdd = 3.0 * rng.next();
                let qd: Vec<f64> = dq.iter().map(|v| v * pd).collect();
                let qdd: Vec<f64> = (0..n).map(|i| dq[i] * pdd + ddq[i] * pd * pd).collect();
                let mut tau = vec![0.0; n];
                rnea(&m, &mut d, &q, &qd, &qdd, &mut tau);
                let want: Vec<f64> = (0..n)
                    .map(|i| {
                        pc.a[i] * pdd + pc.b[i] * pd * pd + pc.c[i] * pd + pc.g[i] + pc.coulomb[i]
                    })
                    .collect();
                assert_close(&format!("{name}: projection"), &tau, &want, 1e-10, 1e-9);
            }
        }
    }
}

/// Coulomb friction at zero velocity is zero (sign(0) = 0) and jumps to ±F_c otherwise.
#[test]
fn coulomb_sign_rule() {
    let m = mixed_dh(DhConvention::Standard);
    let mut d = Data::new(&m);
    let q = [0.3, 0.1, -0.2, 0.5];
    let zero = [0.0; 4];
    let mut rest = [0.0; 4];
    rnea(&m, &mut d, &q, &zero, &zero, &mut rest);
    let mut g = [0.0; 4];
    gravity(&m, &mut d, &q, &mut g);
    assert_close("rest = gravity", &rest, &g, 1e-12, 0.0);
    for sgn in [1.0, -1.0] {
        let qd = [sgn * 1e-9, 0.0, 0.0, 0.0];
        let mut tau = [0.0; 4];
        rnea(&m, &mut d, &q, &qd, &zero, &mut tau);
        // A 1e-9 rad/s velocity changes the rigid and viscous terms by < 1e-8 N·m.
        assert!((tau[0] - g[0] - sgn * m.joints[0].coulomb).abs() < 1e-7);
    }
}

// ---------------------------------------------------------------------------------------------
// Conservation of energy.

/// Over a frictionless rest-to-rest motion, the work of the joint torques equals the change in
/// potential energy (kinetic energy is zero at both ends). The motion is a quintic
/// q(t) = q0 + (q1 - q0) s(t/T) with s(u) = 10u³ - 15u⁴ + 6u⁵ (zero velocity and acceleration at
/// both ends), integrated by composite Simpson with 4000 intervals; PE is from forward
/// kinematics, independent of RNEA. Tolerance 1e-6 relative to the peak instantaneous power
/// times T.
#[test]
fn work_equals_potential_energy_change() {
    let mut models = vec![
        (
            "puma560",
            RobotModel::from_robot(&frictionless(builtin("puma560"))).unwrap(),
        ),
        (
            "ur10",
            RobotModel::from_robot(&frictionless(builtin("ur10"))).unwrap(),
        ),
    ];
    let mut dh = mixed_dh(DhConvention::Modified);
    for j in &mut dh.joints {
        j.viscous = 0.0;
        j.coulomb = 0.0;
    }
    models.push(("mixed dh", dh));
    let mut rng = Rng(4242);
    for (name, m) in models {
        let n = m.dof();
        let mut d = Data::new(&m);
        let q0 = rng.vec(n, 1.5);
        let q1 = rng.vec(n, 1.5);
        let t_end = 1.3;
        let steps = 4000;
        let h = t_end / steps as f64;
        let mut work = 0.0;
        let mut peak: f64 = 0.0;
        let mut tau = vec![0.0; n];
        for k in 0..=steps {
            let u = k as f64 / steps as f64;
            let s = u * u * u * (10.0 - 15.0 * u + 6.0 * u * u);
            let ds = 30.0 * u * u * (1.0 - u) * (1.0 - u) / t_end;
            let dds = 60.0 * u * (1.0 - u) * (1.0 - 2.0 * u) / (t_end * t_end);
            let q: Vec<f64> = (0..n).map(|i| q0[i] + (q1[i] - q0[i]) * s).collect();
            let qd: Vec<f64> = (0..n).map(|i| (q1[i] - q0[i]) * ds).collect();
            let qdd: Vec<f64> = (0..n).map(|i| (q1[i] - q0[i]) * dds).collect();
            rnea(&m, &mut d, &q, &qd, &qdd, &mut tau);
            let p: f64 = tau.iter().zip(&qd).map(|(t, v)| t * v).sum();
            peak = peak.max(p.abs());
            let w = if k == 0 || k == steps {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            work += w * p * h / 3.0;
        }
        let dpe = m.potential_energy(&q1) - m.potential_energy(&q0);
        let tol = 1e-6 * peak * t_end;
        assert!(
            (work - dpe).abs() <= tol,
            "{name}: work {work} J, ΔPE {dpe} J, tol {tol}"
        );
    }
}

// ---------------------------------------------------------------------------------------------
// Closed form.

/// A two-link planar arm (links along x, joints about z, gravity along -y) against the
/// textbook closed form (Spong, Hutchinson, Vidyasagar, ch. 7): with centre-of-mass distances
/// lc1, lc2 and inertias I1, I2 about the COMs,
/// M11 = m1 lc1² + m2 (l1² + lc2² + 2 l1 lc2 c2) + I1 + I2, M12 = m2 (lc2² + l1 lc2 c2) + I2,
/// M22 = m2 lc2² + I2, h = -m2 l1 lc2 s2, tau1 = M11 a1 + M12 a2 + h (2 v1 v2 + v2²) + g1,
/// tau2 = M12 a1 + M22 a2 - h v1² + g2, g1 = (m1 lc1 + m2 l1) g c1 + m2 lc2 g c12,
/// g2 = m2 lc2 g c12. Both DH conventions. Tolerance 1e-10 relative + 1e-12 absolute.
#[test]
fn two_link_planar_closed_form() {
    let (l1, l2, m1, m2, i1, i2) = (0.7, 0.5, 3.0, 2.0, 0.12, 0.05);
    let (lc1, lc2, g) = (0.3, 0.2, 9.81);
    for convention in [DhConvention::Standard, DhConvention::Modified] {
        // Standard DH: frame i at the link's far end, COM at -(l - lc) along x.
        // Modified DH: frame i at the joint, link i's length is the next row's a.
        let (a, com1, com2) = match convention {
            DhConvention::Standard => ([l1, l2], lc1 - l1, lc2 - l2),
            DhConvention::Modified => ([0.0, l1], lc1, lc2),
        };
        let row = |a, mass, cx, izz| DhLink {
            kind: JointKind::Revolute,
            a,
            alpha: 0.0,
            d: 0.0,
            theta: 0.0,
            mass,
            com: [cx, 0.0, 0.0],
            inertia: [izz, izz, izz, 0.0, 0.0, 0.0],
            span: Span::default(),
        };
        let mut r = robot(RobotSource::Dh {
            convention,
            links: vec![row(a[0], m1, com1, i1), row(a[1], m2, com2, i2)],
        });
        r.gravity = [0.0, -g, 0.0];
        r.drives.rotor_inertia = Some(PerJoint::All(0.0));
        let m = RobotModel::from_robot(&r).unwrap();
        let mut d = Data::new(&m);
        let mut rng = Rng(99);
        for _ in 0..50 {
            let q = rng.vec(2, PI);
            let v = rng.vec(2, 2.0);
            let acc = rng.vec(2, 4.0);
            let (c1, c2, c12, s2) = (q[0].cos(), q[1].cos(), (q[0] + q[1]).cos(), q[1].sin());
            let m11 = m1 * lc1 * lc1 + m2 * (l1 * l1 + lc2 * lc2 + 2.0 * l1 * lc2 * c2) + i1 + i2;
            let m12 = m2 * (lc2 * lc2 + l1 * lc2 * c2) + i2;
            let m22 = m2 * lc2 * lc2 + i2;
            let hh = -m2 * l1 * lc2 * s2;
            let g1 = (m1 * lc1 + m2 * l1) * g * c1 + m2 * lc2 * g * c12;
            let g2 = m2 * lc2 * g * c12;
            let want = [
                m11 * acc[0] + m12 * acc[1] + hh * (2.0 * v[0] * v[1] + v[1] * v[1]) + g1,
                m12 * acc[0] + m22 * acc[1] - hh * v[0] * v[0] + g2,
            ];
            let mut tau = [0.0; 2];
            rnea(&m, &mut d, &q, &v, &acc, &mut tau);
            assert_close(&format!("{convention:?} planar"), &tau, &want, 1e-12, 1e-10);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Energy model.

/// Eq. 7 against eq. 6 computed separately (P = V I), and the regeneration rules on a
/// hand-made set of powers.
#[test]
fn motor_power_and_regeneration() {
    let m = puma();
    let dr = m.joints[1].drive;
    for (tau, qd) in [(30.0, 1.2), (-12.0, 0.7), (5.0, -2.0), (0.0, 1.0)] {
        let current = tau / (dr.torque_constant * dr.gear);
        let voltage = dr.resistance * current + dr.back_emf * dr.gear * qd;
        let p = cellc::joint_power(&dr, tau, qd);
        assert!(
            (p - voltage * current).abs() <= 1e-12 * (voltage * current).abs().max(1.0),
            "eq. 7 vs V·I"
        );
    }
    let p = [30.0, -50.0, 5.0];
    assert_eq!(cellc::total_power(&p, Regeneration::Full), -15.0);
    assert_eq!(cellc::total_power(&p, Regeneration::Bus), 0.0);
    assert_eq!(cellc::total_power(&p, Regeneration::None), 35.0);
    let p = [30.0, -10.0, 5.0];
    assert_eq!(cellc::total_power(&p, Regeneration::Bus), 25.0);
}

/// Holding power is sum R G² / (K_T² K_R²) from the gravity check value: recomputed here from
/// the published torques, tolerance 1e-4 relative (the published torques' precision).
#[test]
fn puma_holding_power() {
    let m = puma();
    let mut d = Data::new(&m);
    let q = [0.0, FRAC_PI_4, PI, 0.0, FRAC_PI_4, 0.0];
    let published = [0.0, 31.6399, 6.0351, 0.0, 0.0283, 0.0];
    let want: f64 = m
        .joints
        .iter()
        .zip(published)
        .map(|(j, g)| {
            let k = j.drive.torque_constant * j.drive.gear;
            j.drive.resistance * g * g / (k * k)
        })
        .sum();
    let got = cellc::holding_power(&m, &mut d, &q);
    assert!(
        (got - want).abs() <= 1e-4 * want,
        "holding {got} W vs {want} W"
    );
}

/// Trapezoidal quadrature is exact for power linear in time, and `motion_energy` at rest for
/// T seconds equals holding power times T (tolerance 1e-12 relative).
#[test]
fn energy_quadrature() {
    let mut integ = EnergyIntegrator::new();
    for k in 0..=10 {
        let t = 0.1 * k as f64;
        integ.push(t, &[2.0 * t - 0.5, 1.0]);
    }
    let e = integ.energy();
    // ∫0^1 (2t - 0.5 + 1) dt = 1.5 (total never negative: same for every model).
    assert!((e.full - 1.5).abs() < 1e-12 && (e.bus - 1.5).abs() < 1e-12);
    // none: max(2t - 0.5, 0) + 1 integrates to 1.5625; the kink at t = 0.25 lies inside the
    // step [0.2, 0.3], where the trapezoid gives 0.005 instead of 0.0025: 1.565 exactly.
    assert!((e.none - 1.565).abs() < 1e-12, "none {}", e.none);

    let m = puma();
    let mut d = Data::new(&m);
    let q = vec![0.2, 0.9, 2.5, 0.1, 0.7, 0.0];
    let n = 11;
    let t: Vec<f64> = (0..n).map(|k| 0.3 * k as f64).collect();
    let qs = vec![q.clone(); n];
    let zeros = vec![vec![0.0; 6]; n];
    let e = cellc::motion_energy(&m, &mut d, &t, &qs, &zeros, &zeros).unwrap();
    let hold = cellc::holding_power(&m, &mut d, &q) * 3.0;
    for v in [e.full, e.bus, e.none] {
        assert!((v - hold).abs() <= 1e-12 * hold, "{v} vs {hold}");
    }
}

// ---------------------------------------------------------------------------------------------
// Errors.

#[test]
fn bad_models_are_errors() {
    let e = RobotModel::from_robot(&builtin("puma561")).unwrap_err();
    assert!(matches!(e, DynamicsError::UnknownBuiltin { .. }));
    assert!(e.to_string().contains("puma560"), "{e}");

    let mut r = builtin("puma560");
    r.drives.resistance = Some(PerJoint::Each(vec![1.0; 5]));
    let e = RobotModel::from_robot(&r).unwrap_err();
    assert_eq!(
        e,
        DynamicsError::CountMismatch {
            what: "resistance",
            expected: 6,
            found: 5
        }
    );

    let mut r = builtin("puma560");
    r.drives.torque_constant = Some(PerJoint::All(0.0));
    assert!(matches!(
        RobotModel::from_robot(&r),
        Err(DynamicsError::InvalidValue {
            what: "torque constant",
            ..
        })
    ));

    let mut r = builtin("ur10");
    r.dof = Some(5);
    assert!(matches!(
        RobotModel::from_robot(&r),
        Err(DynamicsError::DofMismatch {
            declared: 5,
            found: 6
        })
    ));

    let row = DhLink {
        kind: JointKind::Revolute,
        a: 0.1,
        alpha: 0.0,
        d: 0.0,
        theta: 0.0,
        mass: 1.0,
        com: [0.0; 3],
        // xy = 0.5 > sqrt(xx yy): a negative principal moment.
        inertia: [0.1, 0.1, 0.1, 0.5, 0.0, 0.0],
        span: Span::default(),
    };
    let r = robot(RobotSource::Dh {
        convention: DhConvention::Standard,
        links: vec![row],
    });
    assert!(matches!(
        RobotModel::from_robot(&r),
        Err(DynamicsError::InvalidValue {
            what: "principal inertia",
            ..
        })
    ));
}

#[test]
fn builtin_names_match_dof() {
    for name in cellc::BUILTIN_NAMES {
        let m = RobotModel::from_robot(&builtin(name)).unwrap();
        assert_eq!(Some(m.dof()), cellc::builtin_dof(name), "{name}");
    }
    assert_eq!(cellc::builtin_dof("nope"), None);
}

// ---------------------------------------------------------------------------------------------
// URDF import.

fn fixture(file: &str, base: &str, tip: &str) -> model::Robot {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/dynamics")
        .join(file);
    robot(RobotSource::Urdf {
        written: file.into(),
        path,
        base: base.into(),
        tip: tip.into(),
        text: None,
    })
}

/// The UR10 URDF against the built-in `ur10`, which is Universal Robots' published DH table
/// with the URDF's inertias transformed into DH frames by hand (no code shared with the URDF
/// importer). The URDF `base_link` is the DH base turned by 180° about z; gravity is along z,
/// so joint torques must agree at every state: tolerance 1e-9 relative + 1e-9 N·m (the URDF
/// writes pi/2 with 12 digits). The tool points agree up to that turn (1e-9 m).
#[test]
fn ur10_urdf_matches_published_dh() {
    let mut dh = builtin("ur10");
    let mut ur = urdf("ur10_robot.urdf", "base_link", "ee_link");
    for r in [&mut dh, &mut ur] {
        r.drives.rotor_inertia = Some(PerJoint::All(1e-5));
        r.friction.viscous = Some(PerJoint::All(0.2));
    }
    let a = RobotModel::from_robot(&dh).unwrap();
    let b = RobotModel::from_robot(&ur).unwrap();
    assert_eq!(b.dof(), 6);
    let names: Vec<&str> = b.joints.iter().map(|j| j.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "shoulder_pan_joint",
            "shoulder_lift_joint",
            "elbow_joint",
            "wrist_1_joint",
            "wrist_2_joint",
            "wrist_3_joint"
        ]
    );
    assert_eq!(b.joints[2].limits.torque, 150.0);
    assert_eq!(b.joints[2].limits.velocity, 3.15);
    assert!((b.joints[2].limits.position.1 - PI).abs() < 1e-10);
    assert!((a.moving_mass() - b.moving_mass()).abs() < 1e-12);
    let (mut da, mut db) = (Data::new(&a), Data::new(&b));
    let mut rng = Rng(2024);
    for _ in 0..50 {
        let q = rng.vec(6, PI);
        let qd = rng.vec(6, 2.0);
        let qdd = rng.vec(6, 5.0);
        let (mut ta, mut tb) = ([0.0; 6], [0.0; 6]);
        rnea(&a, &mut da, &q, &qd, &qdd, &mut ta);
        rnea(&b, &mut db, &q, &qd, &qdd, &mut tb);
        assert_close("ur10 urdf vs dh", &tb, &ta, 1e-9, 1e-9);
        let pa = a.tool_pose(&q).translation.vector;
        let pb = b.tool_pose(&q).translation.vector;
        assert_close(
            "tool point",
            pb.as_slice(),
            &[-pa.x, -pa.y, pa.z],
            1e-9,
            0.0,
        );
    }
}

/// A one-joint pendulum in URDF with a yawed joint origin, an inertial origin, a fixed joint to
/// a rotated tool link, a massless tip and a heavy finger branch (ignored), against the hand
/// computation: G(q) = -(2·0.4 + 1·0.8) g cos q, M = 0.05 + 2·0.4² + 1·0.8² + 0.01 sin²0.5 +
/// 0.02 cos²0.5. Limits and <dynamics> are read. Tolerance 1e-12.
#[test]
fn urdf_fixed_joints_rpy_and_branches() {
    let mut r = fixture("pendulum.urdf", "base_link", "tcp");
    r.drives.rotor_inertia = Some(PerJoint::All(0.0));
    let m = RobotModel::from_robot(&r).unwrap();
    assert_eq!(m.dof(), 1);
    let j = &m.joints[0];
    assert_eq!(j.name, "swing");
    assert_eq!((j.viscous, j.coulomb), (0.7, 1.5));
    assert_eq!(j.limits.position, (-2.0, 2.5));
    assert_eq!((j.limits.torque, j.limits.velocity), (40.0, 3.0));
    assert_eq!(j.limits.acceleration, f64::INFINITY);
    let g = 9.81;
    let (s5, c5) = 0.5f64.sin_cos();
    let inertia = 0.05 + 2.0 * 0.16 + 0.64 + 0.01 * s5 * s5 + 0.02 * c5 * c5;
    let mut d = Data::new(&m);
    let mut mm = DMatrix::zeros(1, 1);
    for q in [-1.0, 0.0, 0.4, 2.0] {
        let mut tau = [0.0];
        gravity(&m, &mut d, &[q], &mut tau);
        assert!((tau[0] + 1.6 * g * f64::cos(q)).abs() < 1e-12, "G({q})");
        mass_matrix(&m, &mut d, &[q], &mut mm);
        assert!((mm[(0, 0)] - inertia).abs() < 1e-12, "M({q})");
        // The tcp sits 0.1 m along the yawed tool x axis: (x, 0.1 sin 0.5, 0) in the arm frame.
        let x = 0.8 + 0.1 * c5;
        let p = m.tool_pose(&[q]).translation.vector;
        assert_close(
            "tcp",
            p.as_slice(),
            &[-0.1 * s5, x * q.cos(), 0.5 - x * q.sin()],
            1e-12,
            0.0,
        );
    }
}

/// A payload at the tool frame (the tcp, at distance r = 0.8 + 0.1 cos 0.5 from the joint axis):
/// a point mass adds m r² to M and -m g r cos q to G; a full inertia adds its moment about the
/// joint axis, rotated by the tool frame's yaw of 0.5. Tolerance 1e-12.
#[test]
fn payload_point_mass_and_inertia() {
    let g = 9.81;
    let (s5, c5) = 0.5f64.sin_cos();
    let base = 0.05 + 2.0 * 0.16 + 0.64 + 0.01 * s5 * s5 + 0.02 * c5 * c5;
    for (inertia, extra) in [
        (None, 0.0),
        (
            Some([0.1, 0.2, 0.3, 0.0, 0.0, 0.0]),
            0.1 * s5 * s5 + 0.2 * c5 * c5,
        ),
    ] {
        let mut r = fixture("pendulum.urdf", "base_link", "tcp");
        r.drives.rotor_inertia = Some(PerJoint::All(0.0));
        r.payload = Some(Payload {
            mass: 0.5,
            com: [0.0, 0.0, 0.0],
            inertia,
            span: Span::default(),
        });
        let m = RobotModel::from_robot(&r).unwrap();
        let mut d = Data::new(&m);
        let mut mm = DMatrix::zeros(1, 1);
        mass_matrix(&m, &mut d, &[0.3], &mut mm);
        let r = 0.8 + 0.1 * c5;
        let want = base + 0.5 * r * r + extra;
        assert!(
            (mm[(0, 0)] - want).abs() < 1e-12,
            "{} vs {want}",
            mm[(0, 0)]
        );
        let mut tau = [0.0];
        gravity(&m, &mut d, &[0.3], &mut tau);
        let want = -(1.6 + 0.5 * r) * g * 0.3f64.cos();
        assert!((tau[0] - want).abs() < 1e-12);
    }
}

#[test]
fn urdf_errors_are_clear() {
    let e = RobotModel::from_robot(&fixture("floating.urdf", "world", "body")).unwrap_err();
    assert_eq!(
        e,
        DynamicsError::UnsupportedJoint {
            joint: "free".into(),
            kind: "floating".into()
        }
    );
    let e = RobotModel::from_robot(&fixture("no_inertial.urdf", "base_link", "arm")).unwrap_err();
    assert_eq!(e, DynamicsError::MissingInertial { link: "arm".into() });
    assert!(e.to_string().contains("arm"));
    let e = RobotModel::from_robot(&urdf("ur10_robot.urdf", "base_link", "gripper")).unwrap_err();
    assert!(
        matches!(&e, DynamicsError::MissingLink { link, available }
            if link == "gripper" && available.iter().any(|l| l == "ee_link")),
        "{e:?}"
    );
    // Reversed: walking up from base_link never reaches ee_link.
    let e = RobotModel::from_robot(&urdf("ur10_robot.urdf", "ee_link", "base_link")).unwrap_err();
    assert!(
        matches!(&e, DynamicsError::BrokenChain { base, tip, .. }
            if base == "ee_link" && tip == "base_link"),
        "{e:?}"
    );
    // Two branches of one tree: the finger is not above the tcp.
    let e = RobotModel::from_robot(&fixture("pendulum.urdf", "finger", "tcp")).unwrap_err();
    assert!(matches!(e, DynamicsError::BrokenChain { .. }), "{e:?}");
    let e = RobotModel::from_robot(&fixture("not_xml.urdf", "a", "a")).unwrap_err();
    assert!(matches!(e, DynamicsError::UrdfParse { .. }), "{e:?}");
    let e = RobotModel::from_robot(&fixture("absent.urdf", "a", "b")).unwrap_err();
    assert!(matches!(e, DynamicsError::UrdfRead { .. }), "{e:?}");
    // The base link equal to the tip: no joint.
    let e = RobotModel::from_robot(&urdf("ur10_robot.urdf", "base_link", "base_link")).unwrap_err();
    assert_eq!(e, DynamicsError::NoJoints);
}

// ---------------------------------------------------------------------------------------------
// `cellc dynamics`.

use cellc::{CsvError, evaluate_csv};

/// Two rows at rest: torques equal the published gravity load (5e-5 N·m), each joint's power is
/// its holding power, and the energy of 0.5 s at rest is holding power × 0.5 s under every
/// regeneration model (1e-9 relative).
#[test]
fn csv_motion_at_rest() {
    let m = puma();
    let q = "0,0.7853981633974483,3.141592653589793,0,0.7853981633974483,0";
    let z = "0,0,0,0,0,0";
    let text = format!("t,q1,q2,q3,q4,q5,q6,...\n0.0,{q},{z},{z}\n\n0.5,{q},{z},{z}\n");
    let eval = evaluate_csv(&m, &text, Regeneration::Bus).unwrap();
    assert_eq!(eval.samples, 2);
    assert_eq!(eval.span, (0.0, 0.5));
    let mut lines = eval.csv.lines();
    assert_eq!(
        lines.next(),
        Some("t,tau1,tau2,tau3,tau4,tau5,tau6,p1,p2,p3,p4,p5,p6,p_total")
    );
    let row: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|c| c.parse().unwrap())
        .collect();
    assert_eq!(row.len(), 14);
    assert_close(
        "csv torques",
        &row[1..7],
        &[0.0, 31.6399, 6.0351, 0.0, 0.0283, 0.0],
        5e-5,
        0.0,
    );
    let mut d = Data::new(&m);
    let qv: Vec<f64> = q.split(',').map(|c| c.parse().unwrap()).collect();
    let hold = cellc::holding_power(&m, &mut d, &qv);
    assert!((row[13] - hold).abs() <= 1e-12 * hold);
    for regen in [Regeneration::Full, Regeneration::Bus, Regeneration::None] {
        let e = eval.energy.get(regen);
        assert!((e - 0.5 * hold).abs() <= 1e-9 * hold, "{regen:?}: {e}");
    }
}

#[test]
fn csv_errors_name_the_line() {
    let m = puma();
    let e = evaluate_csv(&m, "t,q\n0,1,2,3\n", Regeneration::Bus).unwrap_err();
    assert_eq!(
        e,
        CsvError::Columns {
            line: 2,
            expected: 19,
            found: 4,
            dof: 6
        }
    );
    assert!(e.to_string().contains("expected 19"), "{e}");
    let ok = ["0"; 19].join(",");
    let mut bad = ["0"; 19];
    bad[0] = "1";
    bad[4] = "x";
    let text = format!("{ok}\n{}\n", bad.join(","));
    let e = evaluate_csv(&m, &text, Regeneration::Bus).unwrap_err();
    assert_eq!(
        e,
        CsvError::Number {
            line: 2,
            column: 5,
            text: "x".into()
        }
    );
    let e = evaluate_csv(&m, &format!("{ok}\n{ok}\n"), Regeneration::Bus).unwrap_err();
    assert_eq!(e, CsvError::Time { line: 2 });
    // A second non-numeric line is not a header but a bad row.
    let e = evaluate_csv(&m, "t\nt\n", Regeneration::Bus).unwrap_err();
    assert!(matches!(e, CsvError::Columns { line: 2, .. }), "{e:?}");
    assert_eq!(
        evaluate_csv(&m, "t,q\n", Regeneration::Bus),
        Err(CsvError::Empty)
    );
}

#[test]
fn cli_dynamics_reports_missing_cell_file() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cellc"))
        .args([
            "dynamics",
            "no/such/plant.cell",
            "--robot",
            "r",
            "--input",
            "no/such/motion.csv",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("plant.cell"));
}

// ---------------------------------------------------------------------------------------------
// No allocation per call.

/// Counts this thread's heap allocations (tests run in parallel threads).
struct CountingAlloc;

thread_local! {
    static ALLOCATIONS: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

unsafe impl std::alloc::GlobalAlloc for CountingAlloc {
    unsafe fn alloc(&self, layout: std::alloc::Layout) -> *mut u8 {
        let _ = ALLOCATIONS.try_with(|c| c.set(c.get() + 1));
        unsafe { std::alloc::System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: std::alloc::Layout) {
        unsafe { std::alloc::System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: CountingAlloc = CountingAlloc;

fn allocations() -> usize {
    ALLOCATIONS.with(|c| c.get())
}

/// rnea, bias, gravity, mass_matrix (into a right-sized matrix), project and holding_power do
/// not touch the heap once Data and the output buffers exist.
#[test]
fn algorithms_do_not_allocate() {
    for (name, m) in models_under_test() {
        let n = m.dof();
        let mut d = Data::new(&m);
        let q = vec![0.3; n];
        let qd = vec![-0.2; n];
        let qdd = vec![0.9; n];
        let mut tau = vec![0.0; n];
        let mut mm = DMatrix::zeros(n, n);
        let mut pc = PathCoefficients::new(n);
        let before = allocations();
        for _ in 0..10 {
            rnea(&m, &mut d, &q, &qd, &qdd, &mut tau);
            cellc::bias(&m, &mut d, &q, &qd, &mut tau);
            gravity(&m, &mut d, &q, &mut tau);
            mass_matrix(&m, &mut d, &q, &mut mm);
            project(&m, &mut d, &q, &qd, &qdd, &mut pc);
            let _ = cellc::holding_power(&m, &mut d, &q);
        }
        assert_eq!(allocations() - before, 0, "{name}: heap allocations");
    }
    // The counter itself works.
    let before = allocations();
    let v = std::hint::black_box(vec![1u8; 16]);
    assert!(allocations() > before && v.len() == 16);
}

// ---------------------------------------------------------------------------------------------
// Standard versus modified DH.

/// Standard DH rows rewritten as modified DH (row i takes alpha, a of standard row i-1; link i's
/// frame becomes standard frame i moved back by `Tx(a_i) Rx(alpha_i)`, so its centre of mass
/// becomes `Tx(a) Rx(alpha) c` and its inertia `Rx(alpha) I Rx(alpha)ᵀ`) describe the same arm:
/// torques agree at random states. The Puma 560 table (retyped from the shared README) and a
/// 4-joint arm with a prismatic joint; tolerance 1e-9 relative + 1e-10 N·m.
#[test]
fn standard_and_modified_dh_agree() {
    use nalgebra::{Matrix3, Rotation3, Vector3};
    let row = |kind, d, a, alpha, theta, mass, com, inertia| DhLink {
        kind,
        a,
        alpha,
        d,
        theta,
        mass,
        com,
        inertia,
        span: Span::default(),
    };
    let rv = JointKind::Revolute;
    let diag = |x, y, z| [x, y, z, 0.0, 0.0, 0.0];
    let puma_rows = vec![
        row(
            rv,
            0.67183,
            0.0,
            FRAC_PI_2,
            0.0,
            0.0,
            [0.0; 3],
            diag(0.0, 0.35, 0.0),
        ),
        row(
            rv,
            0.0,
            0.4318,
            0.0,
            0.0,
            17.4,
            [-0.3638, 0.006, 0.2275],
            diag(0.13, 0.524, 0.539),
        ),
        row(
            rv,
            0.15005,
            0.0203,
            -FRAC_PI_2,
            0.0,
            4.8,
            [-0.0203, -0.0141, 0.070],
            diag(0.066, 0.086, 0.0125),
        ),
        row(
            rv,
            0.4318,
            0.0,
            FRAC_PI_2,
            0.0,
            0.82,
            [0.0, 0.019, 0.0],
            diag(1.8e-3, 1.3e-3, 1.8e-3),
        ),
        row(
            rv,
            0.0,
            0.0,
            -FRAC_PI_2,
            0.0,
            0.34,
            [0.0; 3],
            diag(0.3e-3, 0.4e-3, 0.3e-3),
        ),
        row(
            rv,
            0.0,
            0.0,
            0.0,
            0.0,
            0.09,
            [0.0, 0.0, 0.032],
            diag(0.15e-3, 0.15e-3, 0.04e-3),
        ),
    ];
    let mixed_rows = vec![
        row(
            rv,
            0.3,
            0.1,
            FRAC_PI_2,
            0.2,
            3.0,
            [0.01, 0.02, -0.05],
            [0.05, 0.04, 0.03, 0.001, 0.002, -0.001],
        ),
        row(
            JointKind::Prismatic,
            0.1,
            0.05,
            -FRAC_PI_2,
            0.3,
            2.0,
            [0.0, 0.03, 0.1],
            [0.02, 0.02, 0.01, 0.0, 0.001, 0.0],
        ),
        row(
            rv,
            0.0,
            0.4,
            0.3,
            -0.4,
            1.5,
            [-0.2, 0.0, 0.01],
            [0.01, 0.03, 0.03, 0.0, 0.0, 0.002],
        ),
    ];
    let to_modified = |rows: &[DhLink]| -> Vec<DhLink> {
        rows.iter()
            .enumerate()
            .map(|(i, r)| {
                let (prev_a, prev_alpha) = if i == 0 {
                    (0.0, 0.0)
                } else {
                    (rows[i - 1].a, rows[i - 1].alpha)
                };
                let rx = Rotation3::from_axis_angle(&Vector3::x_axis(), r.alpha);
                let c = rx * Vector3::from(r.com) + Vector3::new(r.a, 0.0, 0.0);
                let [xx, yy, zz, xy, xz, yz] = r.inertia;
                let i3 = Matrix3::new(xx, xy, xz, xy, yy, yz, xz, yz, zz);
                let im = rx.matrix() * i3 * rx.matrix().transpose();
                DhLink {
                    a: prev_a,
                    alpha: prev_alpha,
                    com: [c.x, c.y, c.z],
                    inertia: [
                        im[(0, 0)],
                        im[(1, 1)],
                        im[(2, 2)],
                        im[(0, 1)],
                        im[(0, 2)],
                        im[(1, 2)],
                    ],
                    ..r.clone()
                }
            })
            .collect()
    };
    let mut rng = Rng(31337);
    for rows in [puma_rows, mixed_rows] {
        let n = rows.len();
        let std_model = RobotModel::from_robot(&robot(RobotSource::Dh {
            convention: DhConvention::Standard,
            links: rows.clone(),
        }))
        .unwrap();
        let mod_model = RobotModel::from_robot(&robot(RobotSource::Dh {
            convention: DhConvention::Modified,
            links: to_modified(&rows),
        }))
        .unwrap();
        let (mut ds, mut dm) = (Data::new(&std_model), Data::new(&mod_model));
        for _ in 0..30 {
            let q = rng.vec(n, PI);
            let qd = rng.vec(n, 2.0);
            let qdd = rng.vec(n, 5.0);
            let (mut ts, mut tm) = (vec![0.0; n], vec![0.0; n]);
            rnea(&std_model, &mut ds, &q, &qd, &qdd, &mut ts);
            rnea(&mod_model, &mut dm, &q, &qd, &qdd, &mut tm);
            assert_close("standard vs modified", &tm, &ts, 1e-10, 1e-9);
        }
    }
}

/// End to end as a user runs it: a cell with a Puma 560, a CSV of 2 s at rest at qn (written
/// here), `--output` to a file. The printed energy under every model equals the holding power
/// computed from the published gravity load times 2 s (the summary prints 3 decimals: 1e-3 J).
#[test]
fn cli_dynamics_end_to_end() {
    let dir = std::env::temp_dir().join(format!("cellc-dyn-e2e-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let input = dir.join("rest.csv");
    let output = dir.join("out.csv");
    let q = "0,0.7853981633974483,3.141592653589793,0,0.7853981633974483,0";
    let z = "0,0,0,0,0,0";
    let mut text = String::from("t,q...,qd...,qdd...\n");
    for k in 0..=20 {
        text.push_str(&format!("{},{q},{z},{z}\n", 0.1 * k as f64));
    }
    std::fs::write(&input, text).unwrap();
    let cell =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/dynamics/puma.cell");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cellc"))
        .arg("dynamics")
        .arg(&cell)
        .args(["--robot", "puma", "--input"])
        .arg(&input)
        .arg("--output")
        .arg(&output)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let m = puma();
    let hold: f64 = m
        .joints
        .iter()
        .zip([0.0, 31.6399, 6.0351, 0.0, 0.0283, 0.0])
        .map(|(j, g)| j.drive.resistance * g * g / (j.drive.torque_constant * j.drive.gear).powi(2))
        .sum();
    for model in ["full", "bus", "none"] {
        let line = stdout
            .lines()
            .find(|l| l.trim_start().starts_with(model))
            .unwrap_or_else(|| panic!("no `{model}` line in {stdout}"));
        let joules: f64 = line.split_whitespace().nth(1).unwrap().parse().unwrap();
        assert!(
            (joules - 2.0 * hold).abs() < 1e-3,
            "{model}: {joules} J vs {} J",
            2.0 * hold
        );
    }
    assert!(stdout.contains("21 samples"), "{stdout}");
    let written = std::fs::read_to_string(&output).unwrap();
    assert_eq!(written.lines().count(), 22);
    assert!(written.starts_with("t,tau1,"));

    // A bad row names its line; the run fails and writes nothing.
    std::fs::write(&input, format!("0,{q},{z},{z}\n0.1,{q},{z}\n")).unwrap();
    let _ = std::fs::remove_file(&output);
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_cellc"))
        .arg("dynamics")
        .arg(&cell)
        .arg("--input")
        .arg(&input)
        .arg("--output")
        .arg(&output)
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1));
    assert!(
        stderr.contains("line 2: 13 columns, expected 19"),
        "{stderr}"
    );
    assert!(!output.exists());
    let _ = std::fs::remove_dir_all(&dir);
}
