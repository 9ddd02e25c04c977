//! The frequency response: a damped frequency sweep settles onto the linear prediction
//! `|(K − ω² M₀ + iω B)⁻¹ [A, 0]ᵀ|` and peaks at the roots of `det(K − ω² M₀) = 0`.

use cart_pendulum::{
    linear_response, natural_frequencies_hz, Axis, Config, Forcing, Grid, Integrator, Parameters,
};
use std::f64::consts::TAU;

/// A small force (θ stays below 0.1 rad, so the nonlinear terms are ~θ²/8 ≈ 1e-3 relative)
/// on the page's "add damping" preset, long enough (200 s) for the transient to die out
/// before the last quarter the amplitudes are read from.
fn damped(k_spring: f64) -> Config {
    Config {
        params: Parameters {
            b_cart: 0.5,
            b_pivot: 0.02,
            k_spring,
            ..Parameters::default()
        },
        forcing: Forcing {
            amplitude: 0.1,
            ..Forcing::default()
        },
        integrator: Integrator::Rk4,
        dt: 5e-3,
        duration: 200.0,
        ..Config::default()
    }
}

/// `(ν, θ amplitude)` of every cell of a frequency sweep.
fn theta_response(base: Config, from_hz: f64, to_hz: f64, count: usize) -> Vec<(f64, f64)> {
    let grid = Grid::new(
        base,
        &[Axis::new("frequency", from_hz, to_hz, count as f64).unwrap()],
    )
    .unwrap();
    (0..grid.cell_count())
        .map(|k| {
            (
                grid.cell_values(k)[0],
                grid.run_cell(k).unwrap().theta_amplitude_rad,
            )
        })
        .collect()
}

/// The frequencies of the curve's interior local maxima, tallest first.
fn peaks(curve: &[(f64, f64)]) -> Vec<f64> {
    let mut found: Vec<(f64, f64)> = curve
        .windows(3)
        .filter(|w| w[1].1 > w[0].1 && w[1].1 > w[2].1)
        .map(|w| w[1])
        .collect();
    found.sort_by(|a, b| b.1.total_cmp(&a.1));
    found.into_iter().map(|(nu, _)| nu).collect()
}

#[test]
fn a_damped_frequency_sweep_peaks_within_2_percent_of_the_linear_natural_frequency() {
    let base = damped(0.0);
    let p = base.params;
    let natural_hz = (p.g * (p.m1 + p.m2) / (p.m1 * p.l)).sqrt() / TAU;
    assert!((natural_hz - 0.80379).abs() < 1e-5);
    // 0.005 Hz steps: 0.6 % of ν, so the grid cannot hide a 2 % miss.
    let curve = theta_response(base, 0.6, 1.0, 81);
    let peak_hz = peaks(&curve)[0];
    assert!(
        (peak_hz / natural_hz - 1.0).abs() < 0.02,
        "peak {peak_hz} Hz vs {natural_hz} Hz"
    );
}

#[test]
fn with_a_wall_spring_the_sweep_peaks_at_both_roots_of_det_k_minus_omega_squared_m0() {
    let base = damped(20.0);
    let [low_hz, high_hz] = natural_frequencies_hz(&base.params);
    let curve = theta_response(base, 0.4, 1.1, 141);
    let mut found = peaks(&curve)[..2].to_vec();
    found.sort_by(f64::total_cmp);
    for (peak, root) in found.into_iter().zip([low_hz, high_hz]) {
        assert!(
            (peak / root - 1.0).abs() < 0.02,
            "peak {peak} Hz vs root {root} Hz"
        );
    }
}

#[test]
fn the_settled_sweep_follows_the_linear_prediction_across_the_page_default_band() {
    let base = damped(0.0);
    for (nu, theta) in theta_response(base, 0.05, 3.0, 12) {
        let [_, predicted] = linear_response(&base.params, 0.1, nu);
        // The nonlinear terms (~θ²/8 < 1e-3) and the transient left after 150 s bound the gap.
        assert!(
            (theta / predicted - 1.0).abs() < 0.02,
            "ν = {nu} Hz: {theta} vs {predicted} rad"
        );
    }
}

#[test]
fn the_natural_frequencies_are_the_roots_of_the_determinant_and_the_free_cart_is_zero() {
    let free = Parameters::default();
    let [zero, pendulum] = natural_frequencies_hz(&free);
    assert_eq!(zero, 0.0);
    let expected = (free.g * (free.m1 + free.m2) / (free.m1 * free.l)).sqrt() / TAU;
    assert!((pendulum / expected - 1.0).abs() < 1e-14);
    let p = Parameters {
        k_spring: 20.0,
        ..free
    };
    let (m11, m12, m22) = (p.m1 + p.m2, p.m2 * p.l, p.m2 * p.l * p.l);
    let (k11, k22) = (p.k_spring, p.m2 * p.g * p.l);
    for nu in natural_frequencies_hz(&p) {
        let w2 = (TAU * nu).powi(2);
        let det = (k11 - w2 * m11) * (k22 - w2 * m22) - (w2 * m12).powi(2);
        let scale = k11 * k22;
        assert!((det / scale).abs() < 1e-12, "ν = {nu}: det {det}");
    }
    // Undamped, the linear amplitude grows without bound at a natural frequency.
    let [_, near] = linear_response(&free, 1.0, pendulum * (1.0 + 1e-9));
    assert!(near > 1e6, "{near}");
    // A constant force on a free cart has no steady amplitude.
    assert!(linear_response(&free, 1.0, 0.0)[0].is_infinite());
}
