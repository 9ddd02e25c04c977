//! Quantities the report's discussion rests on.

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
