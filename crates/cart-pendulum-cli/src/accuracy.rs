//! The accuracy warning: a finished run whose energy balance `E − W_f + W_d` drifts from `E₀`
//! by more than 5 % shows energy no force or damping accounts for, the integrator's error.
//! The page words the same warning beside its scene (`web/accuracy.js`); both measure the
//! drift as the page's integrator-error panel does (`web/run.js` `energyBalance`).

use cart_pendulum::{CartPendulum, Config, EnergyLedger, Integrator, Sample};

/// Above this energy balance error (% of E₀, or of the run's largest E) a run is flagged.
pub const ACCURACY_LIMIT_PERCENT: f64 = 5.0;

/// The largest energy balance error of a run, fed one sample at a time.
pub struct BalanceTracker {
    ledger: Option<EnergyLedger>,
    force: cart_pendulum::Forcing,
    e0_j: Option<f64>,
    max_e_j: f64,
    /// `(E − W_f + W_d − E₀, t)` of the largest size so far.
    worst: (f64, f64),
}

impl BalanceTracker {
    /// A tracker for runs of `config`.
    pub fn new(config: &Config) -> Self {
        BalanceTracker {
            ledger: CartPendulum::new(config.params).ok().map(EnergyLedger::new),
            force: config.forcing,
            e0_j: None,
            max_e_j: 0.0,
            worst: (0.0, 0.0),
        }
    }

    /// Books one sample (in time order).
    pub fn push(&mut self, sample: &Sample) {
        let Some(ledger) = self.ledger.as_mut() else {
            return;
        };
        let t = sample.t;
        let row = ledger.push(t, &sample.state, self.force.force_n(t));
        self.max_e_j = self.max_e_j.max(row.total_j.abs());
        let e0 = *self.e0_j.get_or_insert(row.total_j);
        let error = row.total_j - row.force_work_j + row.damping_loss_j - e0;
        if error.abs() > self.worst.0.abs() {
            self.worst = (error, t);
        }
    }

    /// The signed largest error in % and when it is reached (s).
    pub fn worst_percent(&self) -> (f64, f64) {
        let e0 = self.e0_j.unwrap_or(0.0);
        let by_e0 = e0.abs() >= 1e-3 * self.max_e_j && e0 != 0.0;
        let scale = if by_e0 {
            e0.abs()
        } else if self.max_e_j != 0.0 {
            self.max_e_j
        } else {
            1.0
        };
        (self.worst.0 / scale * 100.0, self.worst.1)
    }
}

/// A percentage as the warning prints it: 98.6, or 1e-9 for tiny ones (as the page does).
fn percent_text(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".to_owned()
    } else if a >= 0.1 {
        format!("{a:.1}")
    } else {
        format!("{a:.0e}")
    }
}

/// How the sentence names each integrator.
fn spoken(integrator: Integrator) -> &'static str {
    match integrator {
        Integrator::SeedEuler => "the report’s Euler",
        Integrator::SemiImplicitEuler => "semi-implicit Euler",
        Integrator::Rk4 => "RK4",
        Integrator::Dopri5 => "Dormand–Prince",
    }
}

/// The largest balance error (%) of an RK4 run of `config`, `None` when it diverges.
fn rk4_percent(config: &Config) -> Option<f64> {
    let rk4 = Config {
        integrator: Integrator::Rk4,
        ..*config
    };
    let mut trajectory = rk4.stream().ok()?;
    let mut tracker = BalanceTracker::new(&rk4);
    for sample in &mut trajectory {
        tracker.push(&sample);
    }
    trajectory
        .diverged_at()
        .is_none()
        .then(|| tracker.worst_percent().0)
}

/// The warning for a finished (not diverged) run of `config`, or `None` within the limit.
pub fn accuracy_warning(config: &Config, tracker: &BalanceTracker) -> Option<String> {
    let (worst, at_s) = tracker.worst_percent();
    // A NaN drift (a run with no energy to measure) is no warning either.
    if worst.abs().is_nan() || worst.abs() <= ACCURACY_LIMIT_PERCENT {
        return None;
    }
    let verb = if worst > 0.0 { "added" } else { "lost" };
    let t = (at_s * 1e6).round() / 1e6;
    let mut text = format!(
        "{} has {verb} {} % energy by t = {t} s that no force or damping accounts for: integrator error, not physics",
        spoken(config.integrator),
        percent_text(worst)
    );
    if config.integrator == Integrator::SeedEuler {
        text.push_str(" (the report’s lesson)");
    }
    match config.integrator {
        Integrator::Rk4 | Integrator::Dopri5 => text.push_str("; a smaller Δt reduces it"),
        _ => match rk4_percent(config) {
            None => text.push_str("; RK4 at the same Δt diverges"),
            Some(p) => {
                let verb = if p > 0.0 {
                    "adds"
                } else if p < 0.0 {
                    "loses"
                } else {
                    "changes"
                };
                text.push_str(&format!(
                    "; RK4 at the same Δt {verb} {} %",
                    percent_text(p)
                ));
            }
        },
    }
    Some(text)
}
