//! Piecewise-linear input signals of a scenario: a strictly increasing
//! `time` column and one column per input, interpolated linearly in time
//! and held outside the table.

/// Piecewise-linear input signals.
#[derive(Debug, Clone, PartialEq)]
pub struct InputTable {
    pub time: Vec<f64>,
    /// (input name, values at `time`).
    pub columns: Vec<(String, Vec<f64>)>,
}

impl InputTable {
    /// The value and slope of column `c` at time t (held outside the table).
    pub fn value_and_slope(&self, c: usize, t: f64) -> (f64, f64) {
        let values = &self.columns[c].1;
        let n = self.time.len();
        if t < self.time[0] || n == 1 {
            return (values[0], 0.0);
        }
        if t >= self.time[n - 1] {
            return (values[n - 1], 0.0);
        }
        let k = self.time.partition_point(|&x| x <= t) - 1;
        let slope = (values[k + 1] - values[k]) / (self.time[k + 1] - self.time[k]);
        (values[k] + slope * (t - self.time[k]), slope)
    }

    /// The first breakpoint strictly after t, if any.
    pub fn next_breakpoint(&self, t: f64) -> Option<f64> {
        self.time.iter().copied().find(|&x| x > t)
    }

    /// The column of input `name`, if the table has one.
    pub fn column(&self, name: &str) -> Option<usize> {
        self.columns.iter().position(|(n, _)| n == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolates_and_holds() {
        let table = InputTable {
            time: vec![0.0, 2.0],
            columns: vec![("shaft.speed".into(), vec![10.0, 30.0])],
        };
        assert_eq!(table.value_and_slope(0, 1.0), (20.0, 10.0));
        assert_eq!(table.value_and_slope(0, 3.0), (30.0, 0.0));
        assert_eq!(table.value_and_slope(0, 0.0), (10.0, 10.0));
        assert_eq!(table.value_and_slope(0, -1.0), (10.0, 0.0));
        assert_eq!(table.next_breakpoint(0.5), Some(2.0));
        assert_eq!(table.column("shaft.speed"), Some(0));
        assert_eq!(table.column("load.Fx"), None);
    }
}
