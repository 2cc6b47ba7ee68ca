//! The flight path as a bounded polyline: the whole run, coarser as it gets longer.

use nalgebra::Vector3;

/// Most points the trail holds.
pub const TRAIL_POINTS_MAX: usize = 512;
/// Spacing of the trail's points at the start of a run, s (5 per second).
pub const TRAIL_INITIAL_PERIOD_S: f64 = 0.2;

/// Positions sampled every `period_s`; when [`TRAIL_POINTS_MAX`] are held, every other point
/// is dropped and the period doubles, so the trail always covers the whole run with at most
/// that many points (a 15-s run keeps its 0.2-s spacing; a one-hour run ends with 8 s).
#[derive(Debug, Clone, PartialEq)]
pub struct Trail {
    points_m: Vec<Vector3<f64>>,
    period_s: f64,
    next_s: f64,
}

impl Default for Trail {
    fn default() -> Self {
        Self {
            points_m: Vec::with_capacity(TRAIL_POINTS_MAX),
            period_s: TRAIL_INITIAL_PERIOD_S,
            next_s: 0.0,
        }
    }
}

impl Trail {
    /// Offers the position at `time_s`; true if it became a new point. Times must not decrease.
    pub fn offer(&mut self, time_s: f64, position_m: Vector3<f64>) -> bool {
        // Half a microsecond of slack: record times are multiples of dt, which is not exact in
        // binary.
        if time_s + 5e-7 < self.next_s {
            return false;
        }
        if self.points_m.len() == TRAIL_POINTS_MAX {
            let kept: Vec<Vector3<f64>> = self.points_m.iter().step_by(2).copied().collect();
            self.points_m = kept;
            self.period_s *= 2.0;
        }
        self.points_m.push(position_m);
        self.next_s += self.period_s;
        while self.next_s <= time_s {
            self.next_s += self.period_s;
        }
        true
    }

    pub fn points_m(&self) -> &[Vector3<f64>] {
        &self.points_m
    }

    /// Current spacing of the points, s.
    pub fn period_s(&self) -> f64 {
        self.period_s
    }
}
