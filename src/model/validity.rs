//! Where the model stops describing a real bearing: a ball deformed by more
//! than a hundredth of its diameter.
//!
//! Eq. 3 is the elastic Hertz law Q = K_c δ^{3/2} with a fixed K_c. ISO 76
//! sets a ball bearing's static load rating where the permanent
//! deformation of ball and race reaches 1e-4 of the ball diameter; an
//! elastic deformation of 1e-2 of it is far past that (with the paper's
//! K_c = 8e9 N/m^1.5 and 7.2 mm balls it is a ball load of about 4.9 kN),
//! so nothing computed there is a bearing's vibration any more. Inputs
//! that drive a bearing there are reported instead of silently integrated
//! (before, an external load of 1e12 N ran 2000 times slower than real
//! time and gave 6e11 N bearing forces without a word).

use super::equations::Model;
use super::state::State;

/// The largest ball deformation the model describes, as a fraction of the
/// ball diameter.
pub const DEFORMATION_LIMIT_OF_DIAMETER: f64 = 0.01;

/// A bearing whose most deformed ball is past the limit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Overload {
    /// When it was found [s].
    pub time: f64,
    /// 0 or 1.
    pub bearing: usize,
    /// The most deformed ball's δ_j [m].
    pub deformation_m: f64,
    /// [`DEFORMATION_LIMIT_OF_DIAMETER`] × the ball diameter [m].
    pub limit_m: f64,
}

impl std::fmt::Display for Overload {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "at t = {} s a ball of bearing {} is deformed by {:.3e} m, more than 1 % of the ball \
             diameter ({:.3e} m): the load is far past any ball bearing's static capacity and the \
             elastic Hertz contact of the model does not describe it; the results from here on are \
             not a bearing's (check load.Fx, load.Fy, shaft.speed and the unbalance)",
            self.time,
            self.bearing + 1,
            self.deformation_m,
            self.limit_m
        )
    }
}

impl Model {
    /// The largest ball deformation δ_j (Eqs. 1-2) of each bearing at `y`
    /// [m]; 0 where no ball touches.
    pub fn largest_deformations(&self, y: &State) -> [f64; 2] {
        let stiffness = self.parameters().bearing.contact_stiffness;
        [0, 1].map(|bearing| {
            let loads = self.ball_loads(y, bearing);
            let largest = loads.force_n[..loads.count]
                .iter()
                .fold(0.0, |a: f64, &q| a.max(q));
            // δ = (Q / K_c)^{2/3}, the inverse of Eq. 3 where a ball touches.
            (largest / stiffness).powf(2.0 / 3.0)
        })
    }

    /// The first bearing past the deformation limit at (t, y), if any.
    pub fn overload(&self, t: f64, y: &State) -> Option<Overload> {
        let limit_m = DEFORMATION_LIMIT_OF_DIAMETER * self.parameters().bearing.ball_diameter_m;
        self.largest_deformations(y)
            .into_iter()
            .enumerate()
            .find(|&(_, deformation_m)| deformation_m > limit_m)
            .map(|(bearing, deformation_m)| Overload {
                time: t,
                bearing,
                deformation_m,
                limit_m,
            })
    }
}
