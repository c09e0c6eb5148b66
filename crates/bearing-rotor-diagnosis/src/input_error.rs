//! Why the inputs a caller gives (the bearing's geometry, the shaft speed,
//! columns sampled with the signal) cannot be diagnosed. Each error names
//! the [`Field`] and the value; the command line and Python phrase the
//! field as their own option or keyword.

use thiserror::Error;

/// An input of the diagnosis, by what it is (not by any option's name).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    /// The number of balls N_b.
    Balls,
    /// The ball diameter d_b [m].
    BallDiameter,
    /// The pitch diameter D_b [m].
    PitchDiameter,
    /// The contact angle α [rad].
    ContactAngle,
    /// A constant shaft speed [rad/s].
    Speed,
    /// The shaft speed sampled with the signal [rad/s].
    SpeedSignal,
    /// The shaft angle sampled with the signal [rad] (a tachometer).
    ShaftAngle,
    /// The healthy record the band energy is compared with.
    Baseline,
}

impl Field {
    /// The field in words, for messages that have no option names.
    pub fn words(self) -> &'static str {
        match self {
            Field::Balls => "the number of balls",
            Field::BallDiameter => "the ball diameter",
            Field::PitchDiameter => "the pitch diameter",
            Field::ContactAngle => "the contact angle",
            Field::Speed => "the shaft speed",
            Field::SpeedSignal => "the shaft speed signal",
            Field::ShaftAngle => "the shaft angle signal",
            Field::Baseline => "the baseline",
        }
    }
}

/// What is wrong with a field's value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum Problem {
    #[error("a bearing has at least 3 balls")]
    TooFewBalls,
    #[error("must be a positive length in metres")]
    NotPositiveLength,
    #[error("must be smaller than the pitch diameter ({pitch_diameter_m} m)")]
    BallNotSmallerThanPitch { pitch_diameter_m: f64 },
    #[error("{balls} balls of {ball_diameter_m} m do not fit on this pitch circle")]
    BallsDoNotFit { balls: usize, ball_diameter_m: f64 },
    #[error("must lie in [0, π/2) rad, i.e. [0°, 90°)")]
    ContactAngleOutOfRange,
    #[error("the shaft must turn: a finite speed above 0 rad/s")]
    NotTurning,
    #[error("is negative: give the speed's magnitude (the direction of rotation does not change the fault frequencies)")]
    Negative,
    #[error(
        "implies a shaft frequency of {shaft_hz:.4} Hz and a ball-pass frequency of \
         {highest_fault_hz:.1} Hz, whose envelope harmonics need a band wider than the \
         {nyquist_hz:.0} Hz below the record's Nyquist frequency"
    )]
    FaultsAboveNyquist {
        shaft_hz: f64,
        highest_fault_hz: f64,
        nyquist_hz: f64,
    },
    #[error(
        "implies a shaft frequency of {shaft_hz:.4} Hz and a cage frequency of \
         {cage_hz:.4} Hz, below the {resolution_hz:.4} Hz resolution of the record"
    )]
    FaultsBelowResolution {
        shaft_hz: f64,
        cage_hz: f64,
        resolution_hz: f64,
    },
    #[error("has {got} samples, the signal {expected}")]
    LengthMismatch { got: usize, expected: usize },
    #[error("is NaN or infinite at sample {index} (counting from 0)")]
    NotFiniteAt { index: usize },
    #[error(
        "lasts {got} s, the record {expected} s: a shorter baseline would be compared at \
         another frequency resolution; give a baseline at least as long as the record"
    )]
    BaselineShorter { got: f64, expected: f64 },
    #[error("is sampled at {got} Hz, the record at {expected} Hz: resample one of them")]
    SampleRateMismatch { got: f64, expected: f64 },
}

/// A refused input: which field, its value (for a column: its first
/// value), and why.
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{} = {value}: {problem}", field.words())]
pub struct InputError {
    pub field: Field,
    pub value: f64,
    pub problem: Problem,
}

impl InputError {
    pub fn new(field: Field, value: f64, problem: Problem) -> InputError {
        InputError {
            field,
            value,
            problem,
        }
    }
}
