//! Quantities the report's discussion rests on.

use crate::dynamics::CartPendulum;
use crate::state::State;

/// Counts sign changes of a velocity, one sample at a time. Exact zeros (such as a start
/// from rest) carry no sign and are skipped, so a start from rest is not a reversal.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ReversalCounter {
    last_sign_positive: Option<bool>,
    /// Reversals seen so far.
    pub count: usize,
}

impl ReversalCounter {
    /// Feeds the next velocity; returns `true` when it reverses the direction of motion.
    pub fn push(&mut self, velocity: f64) -> bool {
        if velocity == 0.0 || velocity.is_nan() {
            return false;
        }
        let positive = velocity > 0.0;
        let reversed = self.last_sign_positive.is_some_and(|last| last != positive);
        self.last_sign_positive = Some(positive);
        if reversed {
            self.count += 1;
        }
        reversed
    }
}

/// The number of direction reversals (sign changes, zeros skipped) in `velocities`.
pub fn count_direction_reversals(velocities: impl IntoIterator<Item = f64>) -> usize {
    let mut counter = ReversalCounter::default();
    velocities.into_iter().for_each(|v| {
        counter.push(v);
    });
    counter.count
}

/// Energies and works at one sample, as [`EnergyLedger::push`] returns them.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct EnergyRow {
    /// Kinetic energy `K` (J).
    pub kinetic_j: f64,
    /// Potential energy `U` (J): gravity on the bob plus the wall spring.
    pub potential_j: f64,
    /// `E = K + U` (J).
    pub total_j: f64,
    /// Horizontal momentum `p` (kg·m/s).
    pub momentum_kg_mps: f64,
    /// Work done by the force so far, `W_f = ∫ f ẋ dt` (J).
    pub force_work_j: f64,
    /// Energy lost to damping so far, `W_d = ∫ (b_cart ẋ² + b_pivot θ̇²) dt` (J), never negative.
    pub damping_loss_j: f64,
    /// The wall spring's share of `U`, `½ k_spring x²` (J).
    pub spring_j: f64,
}

impl EnergyRow {
    /// `E − W_f + W_d` (J): constant (= `E₀`) for an exact solution, so its drift is the
    /// integrator's energy error.
    pub fn balance_j(&self) -> f64 {
        self.total_j - self.force_work_j + self.damping_loss_j
    }
}

/// The energy bookkeeping of a run, one sample at a time: `K`, `U`, `E`, `p` at each
/// sample, and the works `W_f`, `W_d` integrated over the samples with the trapezoidal rule
/// (second order in Δt, so the balance `E − W_f + W_d` of an accurate run stays at `E₀` to
/// O(Δt²) of the power's curvature, not of the integrator).
#[derive(Clone, Copy, Debug)]
pub struct EnergyLedger {
    model: CartPendulum,
    force_work_j: f64,
    damping_loss_j: f64,
    /// `(t, f ẋ, damping power)` at the previous sample.
    last: Option<(f64, f64, f64)>,
}

impl EnergyLedger {
    /// A ledger for runs of `model`, with no work done yet.
    pub fn new(model: CartPendulum) -> Self {
        EnergyLedger {
            model,
            force_work_j: 0.0,
            damping_loss_j: 0.0,
            last: None,
        }
    }

    /// Books the sample at `t_s` with state `state` under the force `force_n` (N); samples
    /// must come in time order.
    pub fn push(&mut self, t_s: f64, state: &State, force_n: f64) -> EnergyRow {
        let m = &self.model;
        let force_power_w = m.force_power(state, force_n);
        let damping_power_w = m.damping_power(state);
        if let Some((t_last, force_last, damping_last)) = self.last {
            let half_dt = 0.5 * (t_s - t_last);
            self.force_work_j += half_dt * (force_last + force_power_w);
            self.damping_loss_j += half_dt * (damping_last + damping_power_w);
        }
        self.last = Some((t_s, force_power_w, damping_power_w));
        let kinetic_j = m.kinetic_energy(state);
        let potential_j = m.potential_energy(state);
        EnergyRow {
            kinetic_j,
            potential_j,
            total_j: kinetic_j + potential_j,
            momentum_kg_mps: m.horizontal_momentum(state),
            force_work_j: self.force_work_j,
            damping_loss_j: self.damping_loss_j,
            spring_j: m.spring_energy(state),
        }
    }
}
