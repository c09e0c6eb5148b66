//! The motor speed profile: `start` until `ramp_start`, then linear to
//! `end` over `ramp_time`, then `end`; and its exact integral, the shaft
//! angle. Closed forms, so the angle has no integration error however the
//! master steps.

/// A linear speed ramp between two constant speeds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedRamp {
    /// Speed before the ramp [rad/s].
    pub start: f64,
    /// Speed after the ramp [rad/s].
    pub end: f64,
    /// Time at which the ramp begins [s].
    pub ramp_start: f64,
    /// Duration of the ramp [s], > 0.
    pub ramp_time: f64,
}

impl SpeedRamp {
    /// The speed at time `t` [rad/s].
    pub fn speed(&self, t: f64) -> f64 {
        let tau = (t - self.ramp_start).clamp(0.0, self.ramp_time);
        self.start + (self.end - self.start) * tau / self.ramp_time
    }

    /// The angular acceleration at `t` [rad/s²] (inside the ramp; 0 outside;
    /// at the ramp's ends the value of the ramp).
    pub fn acceleration(&self, t: f64) -> f64 {
        let tau = t - self.ramp_start;
        if (0.0..=self.ramp_time).contains(&tau) {
            (self.end - self.start) / self.ramp_time
        } else {
            0.0
        }
    }

    /// ∫ speed from `ramp_start` to `t` [rad]: a primitive of the speed,
    /// piecewise linear–quadratic–linear.
    fn primitive(&self, t: f64) -> f64 {
        let tau = t - self.ramp_start;
        let rise = self.end - self.start;
        if tau <= 0.0 {
            self.start * tau
        } else if tau <= self.ramp_time {
            self.start * tau + 0.5 * rise * tau * tau / self.ramp_time
        } else {
            let at_ramp_end = self.start * self.ramp_time + 0.5 * rise * self.ramp_time;
            at_ramp_end + self.end * (tau - self.ramp_time)
        }
    }

    /// The shaft angle at `t`, the integral of the speed from `t0` [rad].
    pub fn angle(&self, t0: f64, t: f64) -> f64 {
        self.primitive(t) - self.primitive(t0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const RUN_UP: SpeedRamp = SpeedRamp {
        start: 20.0,
        end: 300.0,
        ramp_start: 1.0,
        ramp_time: 5.0,
    };

    #[test]
    fn speed_holds_ramps_and_holds() {
        assert_eq!(RUN_UP.speed(0.0), 20.0);
        assert_eq!(RUN_UP.speed(1.0), 20.0);
        assert_eq!(RUN_UP.speed(3.5), 160.0);
        assert_eq!(RUN_UP.speed(6.0), 300.0);
        assert_eq!(RUN_UP.speed(100.0), 300.0);
        assert_eq!(RUN_UP.acceleration(3.0), 56.0);
        assert_eq!(RUN_UP.acceleration(0.5), 0.0);
        assert_eq!(RUN_UP.acceleration(7.0), 0.0);
    }

    #[test]
    fn angle_is_the_integral_of_the_speed() {
        // Areas: 20 rad/s for 1 s; the ramp's trapezoid (20 + 300) / 2 * 5;
        // 300 rad/s for 2 s.
        assert_eq!(RUN_UP.angle(0.0, 1.0), 20.0);
        assert_eq!(RUN_UP.angle(1.0, 6.0), 800.0);
        assert_eq!(RUN_UP.angle(0.0, 8.0), 20.0 + 800.0 + 600.0);
        assert_eq!(RUN_UP.angle(2.0, 2.0), 0.0);
        // Against a fine midpoint rule everywhere, including across the kinks.
        let n = 200_000;
        let (t0, t1) = (0.3, 7.7);
        let h = (t1 - t0) / n as f64;
        let midpoint: f64 = (0..n)
            .map(|i| RUN_UP.speed(t0 + (i as f64 + 0.5) * h) * h)
            .sum();
        assert!((RUN_UP.angle(t0, t1) - midpoint).abs() < 1e-6);
    }

    #[test]
    fn the_angle_is_continuous_at_the_kinks() {
        for t in [RUN_UP.ramp_start, RUN_UP.ramp_start + RUN_UP.ramp_time] {
            let before = RUN_UP.angle(0.0, t - 1e-9);
            let after = RUN_UP.angle(0.0, t + 1e-9);
            assert!((after - before - 2e-9 * RUN_UP.speed(t)).abs() < 1e-9);
        }
    }
}
