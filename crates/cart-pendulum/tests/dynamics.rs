//! The configuration-space model against the report's equations, derived independently.

use cart_pendulum::{limits, CartPendulum, ConfigError, DVec2, Parameters, State};
use num_dual::{hessian, Dual2SVec64, DualNum as _};
use proptest::prelude::*;

fn model(m1: f64, m2: f64, l: f64, g: f64) -> CartPendulum {
    CartPendulum::new(Parameters {
        m1,
        m2,
        l,
        g,
        ..Parameters::default()
    })
    .unwrap()
}

/// Random valid parameters and a state, away from the extremes of the ranges so that the
/// relative tolerances below mean something.
fn params_and_state() -> impl Strategy<Value = (f64, f64, f64, f64, State)> {
    (
        0.05f64..50.0,
        0.05f64..50.0,
        0.05f64..5.0,
        0.0f64..20.0,
        -10.0f64..10.0,
        -7.0f64..7.0,
        -5.0f64..5.0,
        -20.0f64..20.0,
    )
        .prop_map(|(m1, m2, l, g, x, th, xd, thd)| (m1, m2, l, g, State::new(x, th, xd, thd)))
}

fn close(a: f64, b: f64, scale: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * scale.max(1e-300)
}

#[test]
fn mass_matrix_matches_equation_25_at_the_report_defaults() {
    let m = model(1.0, 0.3, 0.5, 9.81);
    let theta = 0.7f64;
    let mm = m.mass_matrix(theta);
    // Column-major: x_axis is the first column.
    assert_eq!(mm.x_axis.x, 1.3);
    assert_eq!(mm.y_axis.y, 0.3 * 0.5 * 0.5);
    assert_eq!(mm.x_axis.y, 0.3 * 0.5 * theta.cos());
    assert_eq!(mm.y_axis.x, mm.x_axis.y);
    let c = m.centrifugal_matrix(theta);
    assert_eq!(c.y_axis.x, -0.3 * 0.5 * theta.sin());
    assert_eq!((c.x_axis.x, c.x_axis.y, c.y_axis.y), (0.0, 0.0, 0.0));
    let g = m.gravity_vector(DVec2::new(0.0, theta));
    assert_eq!(g, DVec2::new(0.0, 0.3 * 9.81 * 0.5 * theta.sin()));
}

#[test]
fn validation_names_the_field_and_its_range_for_each_bad_parameter() {
    let cases: [(&str, Parameters); 8] = [
        (
            "m1",
            Parameters {
                m1: 0.0,
                ..Default::default()
            },
        ),
        (
            "m1",
            Parameters {
                m1: f64::NAN,
                ..Default::default()
            },
        ),
        (
            "m2",
            Parameters {
                m2: -0.3,
                ..Default::default()
            },
        ),
        (
            "l",
            Parameters {
                l: f64::INFINITY,
                ..Default::default()
            },
        ),
        (
            "l",
            Parameters {
                l: 0.0,
                ..Default::default()
            },
        ),
        (
            "g",
            Parameters {
                g: -9.81,
                ..Default::default()
            },
        ),
        (
            "b_cart",
            Parameters {
                b_cart: -1.0,
                ..Default::default()
            },
        ),
        (
            "b_pivot",
            Parameters {
                b_pivot: f64::NAN,
                ..Default::default()
            },
        ),
    ];
    for (field, params) in cases {
        let err = CartPendulum::new(params).unwrap_err();
        assert_eq!(err.field(), field);
        let message = err.to_string();
        assert!(message.starts_with(field), "{message}");
        assert!(message.contains("allowed is"), "{message}");
    }
    let err = CartPendulum::new(Parameters {
        m2: -0.3,
        ..Default::default()
    })
    .unwrap_err();
    assert_eq!(
        err.to_string(),
        "m2 (pendulum mass) = -0.3 is out of range: allowed is 0 < m2 ≤ 1000 kg"
    );
    assert!(matches!(err, ConfigError::OutOfRange { range, .. } if range == limits::M2));
}

#[test]
fn zero_gravity_and_zero_damping_are_valid_edges() {
    let p = Parameters {
        g: 0.0,
        b_cart: 0.0,
        b_pivot: 0.0,
        ..Default::default()
    };
    assert!(CartPendulum::new(p).is_ok());
}

/// The Lagrangian `L = K − U` of docs/physics.md, written from the energies alone (no M, C, G), over
/// `v = [x, θ, ẋ, θ̇]`.
fn lagrangian(m1: f64, m2: f64, l: f64, g: f64, v: [Dual2SVec64<4>; 4]) -> Dual2SVec64<4> {
    let [_x, th, xd, thd] = v;
    let kinetic = xd * xd * (0.5 * (m1 + m2))
        + th.cos() * xd * thd * (m2 * l)
        + thd * thd * (0.5 * m2 * l * l);
    let potential = -(th.cos() * (m2 * g * l)) + m2 * g * l;
    kinetic - potential
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn mass_matrix_is_symmetric_positive_definite_with_the_closed_form_determinant(
        (m1, m2, l, g, s) in params_and_state()
    ) {
        let m = model(m1, m2, l, g);
        let mm = m.mass_matrix(s.q.y);
        prop_assert_eq!(mm.x_axis.y, mm.y_axis.x);
        let det = mm.determinant();
        prop_assert!(mm.x_axis.x > 0.0 && det > 0.0);
        let closed = m.mass_matrix_determinant(s.q.y);
        prop_assert!(closed > 0.0);
        // det from entries suffers cancellation of size ~ (m1+m2) m2 l² ε.
        prop_assert!(close(det, closed, (m1 + m2) * m2 * l * l, 1e-12));
    }

    #[test]
    fn inverse_dynamics_undoes_forward_dynamics(
        (m1, m2, l, g, s) in params_and_state(), f in -100.0f64..100.0, tau2 in -10.0f64..10.0
    ) {
        let m = model(m1, m2, l, g);
        let tau = DVec2::new(f, tau2);
        let qddot = m.forward_dynamics(s.q, s.qdot, tau);
        let back = m.inverse_dynamics(s.q, s.qdot, qddot);
        // Every term of τ is of the size of the largest force in play.
        let scale = f.abs() + tau2.abs() + (m1 + m2) * (qddot.x.abs() + l * qddot.y.abs())
            + m2 * l * (l * qddot.y.abs() + s.qdot.y * s.qdot.y + g);
        prop_assert!(close(back.x, tau.x, scale, 1e-11), "{back} vs {tau}");
        prop_assert!(close(back.y, tau.y, scale * l, 1e-11), "{back} vs {tau}");
    }

    #[test]
    fn newton_equations_8_and_9_hold_for_the_matrix_form_accelerations(
        (m1, m2, l, g, s) in params_and_state(), f in -100.0f64..100.0
    ) {
        let m = model(m1, m2, l, g);
        let a = m.acceleration(&s, f);
        let (th, thd) = (s.q.y, s.qdot.y);
        let eq8 = (m1 + m2) * a.x + m2 * l * th.cos() * a.y - m2 * l * th.sin() * thd * thd - f;
        let eq9 = m2 * l * th.cos() * a.x + m2 * l * l * a.y + m2 * g * l * th.sin();
        let scale8 = f.abs() + (m1 + m2) * a.x.abs() + m2 * l * (a.y.abs() + thd * thd);
        let scale9 = m2 * l * (a.x.abs() + l * a.y.abs() + g);
        prop_assert!(eq8.abs() <= 1e-11 * scale8, "eq8 residual {eq8}");
        prop_assert!(eq9.abs() <= 1e-11 * scale9, "eq9 residual {eq9}");
    }

    #[test]
    fn euler_lagrange_equations_of_l_equal_m_c_g(
        (m1, m2, l, g, s) in params_and_state()
    ) {
        // d/dt ∂L/∂q̇ − ∂L/∂q = H_q̇q̇ q̈ + H_q̇q q̇ − ∂L/∂q, so the Hessian of L gives
        // M = H_q̇q̇ and C (q̇⊙q̇) + G = H_q̇q q̇ − ∂L/∂q.
        let v = nalgebra::SVector::from(s.to_array());
        let (_, grad, h) = hessian(
            |v: nalgebra::SVector<Dual2SVec64<4>, 4>| lagrangian(m1, m2, l, g, [v[0], v[1], v[2], v[3]]),
            &v,
        );
        let m = model(m1, m2, l, g);
        let mm = m.mass_matrix(s.q.y);
        let mass_scale = (m1 + m2) + m2 * l * l;
        prop_assert!(close(h[(2, 2)], mm.x_axis.x, mass_scale, 1e-13));
        prop_assert!(close(h[(2, 3)], mm.y_axis.x, mass_scale, 1e-13));
        prop_assert!(close(h[(3, 2)], mm.x_axis.y, mass_scale, 1e-13));
        prop_assert!(close(h[(3, 3)], mm.y_axis.y, mass_scale, 1e-13));
        let rest = m.centrifugal_matrix(s.q.y) * (s.qdot * s.qdot) + m.gravity_vector(s.q);
        for row in 0..2 {
            let from_l = h[(2 + row, 0)] * s.qdot.x + h[(2 + row, 1)] * s.qdot.y - grad[row];
            let scale = m2 * l * (s.qdot.y * s.qdot.y + s.qdot.x.abs() * s.qdot.y.abs() + g) + 1e-12;
            prop_assert!(close(from_l, rest[row], scale, 1e-12), "row {row}: {from_l} vs {}", rest[row]);
        }
    }

    #[test]
    fn energy_rate_equals_force_power_minus_damping_power(
        (m1, m2, l, g, s) in params_and_state(), f in -100.0f64..100.0,
        b_cart in 0.0f64..5.0, b_pivot in 0.0f64..5.0
    ) {
        let m = CartPendulum::new(Parameters { m1, m2, l, g, b_cart, b_pivot, k_spring: 0.0 }).unwrap();
        let a = m.acceleration(&s, f);
        // dE/dt = ∂E/∂q · q̇ + ∂E/∂q̇ · q̈, with E's gradient from docs/physics.md's K and U.
        let (th, xd, thd) = (s.q.y, s.qdot.x, s.qdot.y);
        let de_dtheta = -m2 * l * th.sin() * xd * thd + m2 * g * l * th.sin();
        let de_dxd = (m1 + m2) * xd + m2 * l * th.cos() * thd;
        let de_dthd = m2 * l * th.cos() * xd + m2 * l * l * thd;
        let rate = de_dtheta * thd + de_dxd * a.x + de_dthd * a.y;
        let expected = m.force_power(&s, f) - m.damping_power(&s);
        let scale = (f.abs() + b_cart * xd.abs()) * xd.abs() + b_pivot * thd * thd
            + de_dtheta.abs() * thd.abs() + de_dxd.abs() * a.x.abs() + de_dthd.abs() * a.y.abs();
        prop_assert!(close(rate, expected, scale, 1e-11), "{rate} vs {expected}");
    }

    #[test]
    fn energies_match_spec_formulas_and_momentum_is_the_first_row_of_m_qdot(
        (m1, m2, l, g, s) in params_and_state()
    ) {
        let m = model(m1, m2, l, g);
        let (th, xd, thd) = (s.q.y, s.qdot.x, s.qdot.y);
        let k = 0.5 * (m1 + m2) * xd * xd + m2 * l * th.cos() * xd * thd + 0.5 * m2 * l * l * thd * thd;
        let k_scale = (m1 + m2) * xd * xd + m2 * l * l * thd * thd;
        prop_assert!(close(m.kinetic_energy(&s), k, k_scale, 1e-13));
        prop_assert!(m.kinetic_energy(&s) >= -1e-15 * k_scale);
        let u = m2 * g * l * (1.0 - th.cos());
        prop_assert!(close(m.potential_energy(&s), u, m2 * g * l, 1e-14));
        let p = (m1 + m2) * xd + m2 * l * th.cos() * thd;
        prop_assert!(close(m.horizontal_momentum(&s), p, (m1 + m2) * xd.abs() + m2 * l * thd.abs(), 1e-14));
    }
}
