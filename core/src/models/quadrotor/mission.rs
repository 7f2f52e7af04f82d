//! A waypoint mission as a path and a guide point on it.
//!
//! The path runs from the start point through every waypoint in straight legs. The guide point
//! sits at arc length s along it, and s is a state of the model:
//! ṡ = V · max(0, 1 − d/R), with d the vehicle's distance from the guide point, V the mission
//! speed and R the arrival radius; ṡ = 0 at the end. So the guide point never gets more than R
//! ahead of the vehicle: when it stands on a waypoint the vehicle is within R of it, which is
//! what "reaching the waypoint" means. The controller flies to the guide point with its
//! velocity ṡ·t̂ as feed-forward.

/// The polyline of a mission.
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    /// Corners: the start point, then the waypoints, m.
    points: Vec<[f64; 3]>,
    /// Arc length at each corner, m (0 at the start).
    lengths: Vec<f64>,
}

impl Path {
    /// The path from `start` through `waypoints`.
    pub fn new(start: [f64; 3], waypoints: &[[f64; 3]]) -> Self {
        let mut points = vec![start];
        points.extend_from_slice(waypoints);
        let mut lengths = vec![0.0];
        for w in points.windows(2) {
            let last = *lengths.last().expect("starts with 0");
            lengths.push(last + distance(&w[0], &w[1]));
        }
        Path { points, lengths }
    }

    /// Total length, m.
    pub fn length(&self) -> f64 {
        *self.lengths.last().expect("at least the start point")
    }

    /// Arc length at waypoint i (0-based, not counting the start), m.
    pub fn waypoint_length(&self, i: usize) -> f64 {
        self.lengths[i + 1]
    }

    /// Number of waypoints (the start point not counted).
    pub fn waypoint_count(&self) -> usize {
        self.points.len() - 1
    }

    /// Point at arc length s (clamped to the path) and the unit tangent of its leg (zero on a
    /// path of zero length).
    pub fn at(&self, s: f64) -> ([f64; 3], [f64; 3]) {
        let s = s.clamp(0.0, self.length());
        // The leg holding s: the last corner at or before it, and never the end corner.
        let n = self.points.len();
        let mut k = 0;
        while k + 2 < n && self.lengths[k + 1] <= s {
            k += 1;
        }
        if n < 2 {
            return (self.points[0], [0.0; 3]);
        }
        let (a, b) = (self.points[k], self.points[k + 1]);
        let len = self.lengths[k + 1] - self.lengths[k];
        if len <= 0.0 {
            return (b, [0.0; 3]);
        }
        let f = (s - self.lengths[k]) / len;
        let mut p = [0.0; 3];
        let mut t = [0.0; 3];
        for i in 0..3 {
            p[i] = a[i] + f * (b[i] - a[i]);
            t[i] = (b[i] - a[i]) / len;
        }
        (p, t)
    }

    /// Index (1-based) of the next waypoint ahead of arc length s (the count + 1 once done).
    pub fn next_waypoint(&self, s: f64) -> usize {
        (1..self.points.len())
            .find(|&i| self.lengths[i] > s + 1e-9)
            .unwrap_or(self.points.len())
    }
}

/// The guide point's rate ṡ = V · max(0, 1 − d/R) (0 at the end of the path), m/s.
pub fn guide_rate(path: &Path, s: f64, distance_to_guide: f64, speed: f64, radius: f64) -> f64 {
    if s >= path.length() {
        return 0.0;
    }
    speed * (1.0 - distance_to_guide / radius).max(0.0)
}

/// Euclidean distance, m.
pub fn distance(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_path_passes_through_every_corner_with_unit_tangents() {
        let p = Path::new([0.0; 3], &[[0.0, 0.0, 1.0], [3.0, 4.0, 1.0]]);
        assert_eq!(p.length(), 6.0);
        assert_eq!(p.waypoint_length(0), 1.0);
        let (a, t) = p.at(0.5);
        assert_eq!(a, [0.0, 0.0, 0.5]);
        assert_eq!(t, [0.0, 0.0, 1.0]);
        let (b, t) = p.at(1.0 + 2.5);
        assert_eq!(b, [1.5, 2.0, 1.0]);
        assert_eq!(t, [0.6, 0.8, 0.0]);
        assert_eq!(p.at(99.0).0, [3.0, 4.0, 1.0]);
        assert_eq!(p.next_waypoint(0.0), 1);
        assert_eq!(p.next_waypoint(1.0), 2);
        assert_eq!(p.next_waypoint(6.0), 3);
    }

    #[test]
    fn the_guide_waits_for_the_vehicle_and_stops_at_the_end() {
        let p = Path::new([0.0; 3], &[[1.0, 0.0, 0.0]]);
        assert_eq!(guide_rate(&p, 0.2, 0.0, 2.0, 0.5), 2.0);
        assert_eq!(guide_rate(&p, 0.2, 0.25, 2.0, 0.5), 1.0);
        assert_eq!(guide_rate(&p, 0.2, 0.6, 2.0, 0.5), 0.0);
        assert_eq!(guide_rate(&p, 1.0, 0.0, 2.0, 0.5), 0.0);
    }
}
