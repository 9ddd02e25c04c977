//! The stroboscopic (Poincaré) section: the states at `t = k / ν`, multiples of the forcing
//! period. A periodic response at the forcing frequency shows as one point, a subharmonic as
//! a few, a quasi-periodic one as a closed curve and a chaotic one as a cloud.

use crate::config::Config;
use crate::dynamics::CartPendulum;
use crate::forcing::Forcing;
use crate::state::{Sample, State};

/// Picks the section's states out of a run's samples, fed in time order. A strobe time
/// between two samples is filled in by cubic Hermite interpolation with the exact
/// derivatives `(q̇, q̈)` at both ends (error O(Δt⁴), like RK4's own).
#[derive(Clone, Debug)]
pub struct Stroboscope {
    model: CartPendulum,
    forcing: Forcing,
    period_s: f64,
    next_k: u64,
    last: Option<(Sample, State)>,
}

impl Stroboscope {
    /// The section of `config`'s forcing period `1 / ν`; `None` when `ν = 0` (no period)
    /// or the parameters are invalid.
    pub fn new(config: &Config) -> Option<Self> {
        let frequency_hz = config.forcing.frequency;
        if !(frequency_hz > 0.0 && frequency_hz.is_finite()) {
            return None;
        }
        Some(Stroboscope {
            model: CartPendulum::new(config.params).ok()?,
            forcing: config.forcing,
            period_s: 1.0 / frequency_hz,
            next_k: 0,
            last: None,
        })
    }

    /// The forcing period `1 / ν` (s).
    pub fn period_s(&self) -> f64 {
        self.period_s
    }

    /// Feeds the next sample; calls `out` with each section state `(t = k/ν, state)` that
    /// falls in `(previous sample, this sample]` (the first call also takes `t = 0`).
    pub fn push(&mut self, sample: Sample, mut out: impl FnMut(Sample)) {
        let derivative = State {
            q: sample.state.qdot,
            qdot: self
                .model
                .acceleration(&sample.state, self.forcing.force_n(sample.t)),
        };
        loop {
            // k/ν, not a running sum: the strobe does not drift over many periods.
            let t_k = self.next_k as f64 * self.period_s;
            if t_k > sample.t {
                break;
            }
            let state = match self.last {
                Some((before, d0)) if t_k < sample.t && t_k > before.t => {
                    hermite(before, d0, sample, derivative, t_k)
                }
                // Exactly on a sample (or before the first): that sample's own state.
                _ => sample.state,
            };
            out(Sample { t: t_k, state });
            self.next_k += 1;
        }
        self.last = Some((sample, derivative));
    }
}

/// The cubic Hermite interpolant through `(a, da)` and `(b, db)` at `t_s`.
fn hermite(a: Sample, da: State, b: Sample, db: State, t_s: f64) -> State {
    let h = b.t - a.t;
    let s = (t_s - a.t) / h;
    let s2 = s * s;
    let s3 = s2 * s;
    let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    let h10 = s3 - 2.0 * s2 + s;
    let h01 = -2.0 * s3 + 3.0 * s2;
    let h11 = s3 - s2;
    a.state * h00 + da * (h10 * h) + b.state * h01 + db * (h11 * h)
}
