//! Time integrators: the report's scheme and accurate ones beside it.

use crate::control::closed_loop::ControlLoop;
use crate::dynamics::CartPendulum;
use crate::error::ConfigError;
use crate::forcing::Forcing;
use crate::state::State;
use core::fmt;
use core::str::FromStr;

/// How the equations of motion are stepped in time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Integrator {
    /// The report's scheme (docs/physics.md, "the report's integrator"): `q̇ᵢ₊₁ = q̇ᵢ + q̈ᵢ Δt`,
    /// `qᵢ₊₁ = qᵢ + q̇ᵢ Δt + ½ q̈ᵢ Δt²`. First order; adds energy.
    SeedEuler,
    /// Symplectic Euler: velocity first, then position with the new velocity. First
    /// order, but energy error stays bounded instead of growing.
    SemiImplicitEuler,
    /// Classical fourth-order Runge–Kutta with the fixed step Δt.
    #[default]
    Rk4,
    /// Adaptive Dormand–Prince 5(4) with error control, its dense output sampled on the
    /// Δt grid.
    Dopri5,
}

impl Integrator {
    /// Every integrator, in the order the UI lists them.
    pub const ALL: [Integrator; 4] = [
        Integrator::SeedEuler,
        Integrator::SemiImplicitEuler,
        Integrator::Rk4,
        Integrator::Dopri5,
    ];

    /// The name the CLI, the JS API and the URL use.
    pub const fn name(self) -> &'static str {
        match self {
            Integrator::SeedEuler => "seed-euler",
            Integrator::SemiImplicitEuler => "semi-implicit-euler",
            Integrator::Rk4 => "rk4",
            Integrator::Dopri5 => "dopri5",
        }
    }

    /// The label the page's integrator menu shows.
    pub const fn label(self) -> &'static str {
        match self {
            Integrator::SeedEuler => "Report's Euler (faithful)",
            Integrator::SemiImplicitEuler => "Semi-implicit Euler",
            Integrator::Rk4 => "RK4",
            Integrator::Dopri5 => "Adaptive Dormand–Prince",
        }
    }
}

impl FromStr for Integrator {
    type Err = ConfigError;
    fn from_str(s: &str) -> Result<Self, ConfigError> {
        Integrator::ALL
            .into_iter()
            .find(|i| i.name() == s)
            .ok_or(ConfigError::UnknownIntegrator)
    }
}

impl fmt::Display for Integrator {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Error tolerances of the adaptive integrator, per component of `(q, q̇)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dopri5Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance (in the component's SI unit).
    pub atol: f64,
}

impl Default for Dopri5Tolerances {
    /// Tight enough to hold energy to ~1e-11 relative over the report's 20 s runs.
    fn default() -> Self {
        Dopri5Tolerances {
            rtol: 1e-12,
            atol: 1e-12,
        }
    }
}

/// The total horizontal force on the cart inside a step: the periodic forcing alone, or with
/// a feedback controller's force added (which needs the state).
///
/// One concrete type rather than a generic parameter, so each integrator is compiled once
/// (the wasm module carries one Dormand–Prince, not one per kind of force).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Drive<'a> {
    /// `f(t)`.
    pub(crate) forcing: &'a Forcing,
    /// The controller, or `None`.
    pub(crate) control: Option<&'a ControlLoop>,
}

impl Drive<'_> {
    /// The force (N) at time `t_s` in state `y`.
    fn force_n(&self, t_s: f64, y: &State) -> f64 {
        let f = self.forcing.force_n(t_s);
        // Without a controller the force is f(t) itself, so such runs are the report's to the bit.
        match self.control {
            None => f,
            Some(control) => f + control.force_n(y),
        }
    }
}

impl<'a> From<&'a Forcing> for Drive<'a> {
    fn from(forcing: &'a Forcing) -> Self {
        Drive {
            forcing,
            control: None,
        }
    }
}

impl<'a> From<&Drive<'a>> for Drive<'a> {
    fn from(drive: &Drive<'a>) -> Self {
        *drive
    }
}

/// The time derivative of the state: `(q̇, q̈)`.
pub(crate) fn derivative(model: &CartPendulum, drive: &Drive, t: f64, y: &State) -> State {
    State {
        q: y.qdot,
        qdot: model.acceleration(y, drive.force_n(t, y)),
    }
}

/// One fixed step of Δt from `(t, y)` for the fixed-step methods.
pub(crate) fn fixed_step<'a>(
    integrator: Integrator,
    model: &CartPendulum,
    forcing: impl Into<Drive<'a>>,
    t: f64,
    y: &State,
    dt: f64,
) -> State {
    fixed_step_with(integrator, model, &forcing.into(), t, y, dt)
}

fn fixed_step_with(
    integrator: Integrator,
    model: &CartPendulum,
    forcing: &Drive,
    t: f64,
    y: &State,
    dt: f64,
) -> State {
    match integrator {
        Integrator::SeedEuler => {
            let qddot = model.acceleration(y, forcing.force_n(t, y));
            // Operand order as in the report's MATLAB line, so rounding matches it:
            // q + q_dot*dt + 0.5*q_ddot*dt^2.
            State {
                q: y.q + y.qdot * dt + qddot * 0.5 * (dt * dt),
                qdot: y.qdot + qddot * dt,
            }
        }
        Integrator::SemiImplicitEuler => {
            let qdot = y.qdot + model.acceleration(y, forcing.force_n(t, y)) * dt;
            State {
                q: y.q + qdot * dt,
                qdot,
            }
        }
        Integrator::Rk4 | Integrator::Dopri5 => {
            let half = 0.5 * dt;
            let k1 = derivative(model, forcing, t, y);
            let k2 = derivative(model, forcing, t + half, &(*y + k1 * half));
            let k3 = derivative(model, forcing, t + half, &(*y + k2 * half));
            let k4 = derivative(model, forcing, t + dt, &(*y + k3 * dt));
            *y + (k1 + k2 * 2.0 + k3 * 2.0 + k4) * (dt / 6.0)
        }
    }
}

// Dormand–Prince 5(4) tableau (Hairer, Nørsett & Wanner, Solving ODEs I, II.5).
const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense-output coefficients (Hairer's `contd5`).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Steps below this many seconds mean the controller has given up: the run diverged.
const DOPRI5_MIN_STEP_S: f64 = 1e-12;
/// The largest adaptive step (s): keeps the error estimate honest against fast forcing.
const DOPRI5_MAX_STEP_S: f64 = 0.05;
/// Step attempts allowed per output sample. A stiff set-up would otherwise grind through
/// millions of tiny steps and freeze the page; past this it is reported as divergence.
const DOPRI5_MAX_ATTEMPTS_PER_SAMPLE: u32 = 500;

/// The adaptive Dormand–Prince integrator's state between accepted steps.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Dopri5 {
    tolerances: Dopri5Tolerances,
    /// Start of the last accepted step.
    t0: f64,
    /// Length of the last accepted step (0 before the first).
    h_done: f64,
    /// Proposed length of the next step.
    h_next: f64,
    /// Solution at `t0 + h_done`.
    y: State,
    /// Derivative at `t0 + h_done` (first-same-as-last).
    k_last: State,
    /// Dense-output polynomial of the last step.
    cont: [State; 5],
}

impl Dopri5 {
    pub(crate) fn new<'a>(
        model: &CartPendulum,
        forcing: impl Into<Drive<'a>>,
        t: f64,
        y: State,
        dt: f64,
        tolerances: Dopri5Tolerances,
    ) -> Self {
        let k_last = derivative(model, &forcing.into(), t, &y);
        Dopri5 {
            tolerances,
            t0: t,
            h_done: 0.0,
            h_next: dt.min(DOPRI5_MAX_STEP_S),
            y,
            k_last,
            cont: [
                y,
                State::default(),
                State::default(),
                State::default(),
                State::default(),
            ],
        }
    }

    fn t_end(&self) -> f64 {
        self.t0 + self.h_done
    }

    /// Advances with accepted steps until `t` is covered, then interpolates the state at `t`.
    /// `None` when the step size collapses, the step budget runs out, or the state stops
    /// being finite.
    pub(crate) fn state_at<'a>(
        &mut self,
        model: &CartPendulum,
        forcing: impl Into<Drive<'a>>,
        t: f64,
    ) -> Option<State> {
        self.state_at_with(model, &forcing.into(), t)
    }

    fn state_at_with(&mut self, model: &CartPendulum, forcing: &Drive, t: f64) -> Option<State> {
        let mut attempts_left = DOPRI5_MAX_ATTEMPTS_PER_SAMPLE;
        while self.t_end() < t {
            self.step(model, forcing, &mut attempts_left)?;
        }
        if self.h_done == 0.0 {
            return Some(self.y);
        }
        let s = (t - self.t0) / self.h_done;
        let s1 = 1.0 - s;
        let [r1, r2, r3, r4, r5] = self.cont;
        Some(r1 + (r2 + (r3 + (r4 + r5 * s1) * s) * s1) * s)
    }

    fn step(
        &mut self,
        model: &CartPendulum,
        forcing: &Drive,
        attempts_left: &mut u32,
    ) -> Option<()> {
        let t = self.t_end();
        let y = self.y;
        let k1 = self.k_last;
        let mut h = self.h_next;
        loop {
            if h.is_nan() || h < DOPRI5_MIN_STEP_S || *attempts_left == 0 {
                return None;
            }
            *attempts_left -= 1;
            let f = |dt: f64, s: State| derivative(model, forcing, t + dt, &s);
            let k2 = f(C2 * h, y + k1 * (A21 * h));
            let k3 = f(C3 * h, y + (k1 * A31 + k2 * A32) * h);
            let k4 = f(C4 * h, y + (k1 * A41 + k2 * A42 + k3 * A43) * h);
            let k5 = f(C5 * h, y + (k1 * A51 + k2 * A52 + k3 * A53 + k4 * A54) * h);
            let k6 = f(
                h,
                y + (k1 * A61 + k2 * A62 + k3 * A63 + k4 * A64 + k5 * A65) * h,
            );
            let y_new = y + (k1 * A71 + k3 * A73 + k4 * A74 + k5 * A75 + k6 * A76) * h;
            let k7 = f(h, y_new);
            let err = (k1 * E1 + k3 * E3 + k4 * E4 + k5 * E5 + k6 * E6 + k7 * E7) * h;

            let Dopri5Tolerances { rtol, atol } = self.tolerances;
            let (a, b, e) = (y.to_array(), y_new.to_array(), err.to_array());
            let mut sum = 0.0;
            for i in 0..4 {
                let scale = atol + rtol * a[i].abs().max(b[i].abs());
                let r = e[i] / scale;
                sum += r * r;
            }
            let err_norm = libm::sqrt(sum / 4.0);
            if !err_norm.is_finite() {
                h *= 0.2;
                continue;
            }
            // Standard controller: safety 0.9, growth clamped to [0.2, 5].
            let factor = (0.9 * libm::pow(err_norm.max(1e-10), -0.2)).clamp(0.2, 5.0);
            if err_norm <= 1.0 {
                let ydiff = y_new + y * -1.0;
                let bspl = k1 * h + ydiff * -1.0;
                self.cont = [
                    y,
                    ydiff,
                    bspl,
                    ydiff + k7 * -h + bspl * -1.0,
                    (k1 * D1 + k3 * D3 + k4 * D4 + k5 * D5 + k6 * D6 + k7 * D7) * h,
                ];
                self.t0 = t;
                self.h_done = h;
                self.y = y_new;
                self.k_last = k7;
                self.h_next = (h * factor).min(DOPRI5_MAX_STEP_S);
                return Some(());
            }
            h *= factor.min(1.0);
        }
    }
}
