//! How big an error is: the weighted rms norm both adaptive integrators
//! control (Hairer, Nørsett & Wanner I, II.4 eq. 4.11), with a size per
//! state that is absolute, relative, or both.

use crate::model::State;

/// Per state i, an error e_i counts as tolerance × (absolute_i +
/// relative_i × max(|y_i|, |y_new_i|)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ErrorScale {
    /// The size below which a state's error is measured absolutely.
    pub absolute: State,
    /// 1 where the error is also measured against the state itself, 0
    /// where it is measured against `absolute` only.
    pub relative: State,
}

impl ErrorScale {
    /// Every state measured against `absolute` and against itself.
    pub fn mixed(absolute: State) -> Self {
        ErrorScale {
            absolute,
            relative: State::from_element(1.0),
        }
    }

    /// rms over the states of e_i / size_i; infinite when not a number, so
    /// that a step producing NaN is rejected.
    #[inline]
    pub fn norm(&self, error: &State, y: &State, y_new: &State, tolerance: f64) -> f64 {
        let mut sum = 0.0;
        for i in 0..error.len() {
            let size =
                tolerance * (self.absolute[i] + self.relative[i] * y[i].abs().max(y_new[i].abs()));
            let e = error[i] / size;
            sum += e * e;
        }
        let norm = (sum / error.len() as f64).sqrt();
        if norm.is_nan() {
            f64::INFINITY
        } else {
            norm
        }
    }
}
