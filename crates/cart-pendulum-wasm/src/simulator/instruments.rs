//! The teaching instruments' numbers for the last run: energies and works, direction
//! reversals, and the terms of equation (25) at one sample.
//!
//! Each returns a flat `Float64Array` (no objects, no formatting): the page does the
//! aggregate math (drift, deviations) itself, which keeps the module small.

use super::{Simulator, ROW};
use cart_pendulum::{CartPendulum, DVec2, EnergyLedger, ReversalCounter, State};
use wasm_bindgen::prelude::*;

/// Numbers per row of [`Simulator::energies`]: `K, U, E, p, W_f, W_d`.
pub const ENERGY_ROW: usize = 6;

/// Numbers returned by [`Simulator::dynamics_at`]: `M` (4), `C` (4), `G`, `q̈`, `τ`, residual (2 each).
pub const DYNAMICS_LEN: usize = 16;

fn state(row: &[f64]) -> State {
    State::new(row[1], row[2], row[3], row[4])
}

#[wasm_bindgen]
impl Simulator {
    /// Rows `[K, U, E, p, W_f, W_d]` (J, J, J, kg·m/s, J, J), one per sample of the last
    /// run, from the core's [`EnergyLedger`] (`W_f = ∫ f ẋ dt`, `W_d = ∫ (b_cart ẋ² +
    /// b_pivot θ̇²) dt` by the trapezoidal rule; `U` includes the wall spring).
    pub fn energies(&self) -> Vec<f64> {
        let Some(model) = self.model() else {
            return Vec::new();
        };
        let mut ledger = EnergyLedger::new(model);
        let mut out = Vec::with_capacity(self.force_column().len() * ENERGY_ROW);
        for (row, &f) in self.rows.chunks_exact(ROW).zip(self.force_column()) {
            let e = ledger.push(row[0], &state(row), f);
            out.extend_from_slice(&[
                e.kinetic_j,
                e.potential_j,
                e.total_j,
                e.momentum_kg_mps,
                e.force_work_j,
                e.damping_loss_j,
            ]);
        }
        out
    }

    /// Times (s) of the last run's cart direction reversals: the samples where ẋ changes
    /// sign (exact zeros skipped, so a start from rest is not one).
    pub fn reversals(&self) -> Vec<f64> {
        let mut counter = ReversalCounter::default();
        self.rows
            .chunks_exact(ROW)
            .filter(|row| counter.push(row[3]))
            .map(|row| row[0])
            .collect()
    }

    /// Equation (25) at sample `index` (clamped): `M` (row-major, 4), `C` (row-major, 4),
    /// `G` (2), `q̈` (2), `τ = [f − b_cart ẋ, −b_pivot θ̇]` (2) and `τ − (M q̈ + C q̇² + G)` (2).
    #[wasm_bindgen(js_name = dynamicsAt)]
    pub fn dynamics_at(&self, index: f64) -> Vec<f64> {
        let last = self.sample_count().saturating_sub(1);
        // `as` saturates NaN and negatives to 0, so any number is a valid index here.
        let i = (index.round() as usize).min(last);
        let (Some(row), Some(model)) = (self.rows.get(i * ROW..i * ROW + ROW), self.model()) else {
            return Vec::new();
        };
        let s = state(row);
        let f = self.force_column().get(i).copied().unwrap_or(0.0);
        let qddot = model.acceleration(&s, f);
        let tau = DVec2::new(f, 0.0) + model.damping_force(s.qdot);
        let residual = tau - model.inverse_dynamics(s.q, s.qdot, qddot);
        let mut out = Vec::with_capacity(DYNAMICS_LEN);
        out.extend_from_slice(&model.mass_matrix(s.q.y).transpose().to_cols_array());
        out.extend_from_slice(&model.centrifugal_matrix(s.q.y).transpose().to_cols_array());
        for v in [model.gravity_vector(s.q), qddot, tau, residual] {
            out.extend_from_slice(&v.to_array());
        }
        out
    }
}

impl Simulator {
    /// The model of the current config (validated, so always `Some`).
    fn model(&self) -> Option<CartPendulum> {
        CartPendulum::new(self.config.params).ok()
    }
}
