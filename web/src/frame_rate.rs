//! The page's frame rate as the student sees it, and when to offer the lighter drawing mode: a
//! machine that draws the page slowly (software rendering, an old laptop) gets the offer once its
//! frame rate has stayed low for a few seconds, not at the first slow frame (the first frames,
//! a lesson switch and an analysis slice are slow everywhere).

/// Frames per second below which drawing counts as slow.
pub const SLOW_FPS: f64 = 20.0;
/// How long the frame rate must stay below [`SLOW_FPS`] before the lighter mode is offered, s.
pub const SLOW_FOR_S: f64 = 3.0;
/// Time constant of the smoothed frame rate, s.
const SMOOTHING_S: f64 = 1.0;
/// Longest frame interval taken into account, s (a hidden tab's pause is not a slow machine).
const MAX_INTERVAL_S: f64 = 2.0;

/// The smoothed frame rate and how long it has been slow.
#[derive(Clone, Debug, Default)]
pub struct FrameRate {
    /// Smoothed frames per second (0 before the first frame).
    fps: f64,
    /// Real time the smoothed rate has been below [`SLOW_FPS`] without a break, s.
    slow_for: f64,
}

impl FrameRate {
    /// Takes the real time `dt` (s) since the last frame.
    pub fn frame(&mut self, dt: f64) {
        if !(dt > 0.0 && dt <= MAX_INTERVAL_S) {
            return;
        }
        let rate = 1.0 / dt;
        if self.fps == 0.0 {
            self.fps = rate;
        } else {
            // An exponential average over about SMOOTHING_S of real time, whatever the rate.
            let w = (dt / SMOOTHING_S).min(1.0);
            self.fps += w * (rate - self.fps);
        }
        if self.fps < SLOW_FPS {
            self.slow_for += dt;
        } else {
            self.slow_for = 0.0;
        }
    }

    /// Smoothed frames per second (0 before the first frame).
    pub fn fps(&self) -> f64 {
        self.fps
    }

    /// Whether the page has drawn slowly for long enough to offer the lighter mode.
    pub fn is_slow(&self) -> bool {
        // (A hair under, so that 15 frames of 0.2 s count as the 3 s they are.)
        self.slow_for >= SLOW_FOR_S - 1e-9
    }
}

/// Time constant of the real-time factor, s.
const RTF_WINDOW_S: f64 = 1.0;

/// How fast simulated time runs against real time, as the top bar shows it: the ratio of the
/// simulated and the real seconds of the last frames, each decayed over about
/// [`RTF_WINDOW_S`] of real time. A ratio of sums, not an average of each frame's ratio: a run
/// stepped in the worker brings its steps in batches that need not match the frames (none in
/// one frame, two in the next, one after a short frame), and a short frame with a batch would
/// otherwise read as many times real time.
#[derive(Clone, Debug, Default)]
pub struct RealTimeMeter {
    sim_s: f64,
    real_s: f64,
}

impl RealTimeMeter {
    /// Takes a frame of `real_s` seconds that advanced the run by `sim_s` seconds.
    pub fn frame(&mut self, sim_s: f64, real_s: f64) {
        if !(real_s > 0.0 && real_s <= MAX_INTERVAL_S && sim_s.is_finite()) {
            return;
        }
        let keep = (-real_s / RTF_WINDOW_S).exp();
        self.sim_s = self.sim_s * keep + sim_s;
        self.real_s = self.real_s * keep + real_s;
    }

    /// Simulated seconds per real second (0 before the first frame).
    pub fn factor(&self) -> f64 {
        if self.real_s > 0.0 {
            self.sim_s / self.real_s
        } else {
            0.0
        }
    }

    /// Forgets the frames (a pause: the run starts its count again).
    pub fn clear(&mut self) {
        *self = Self::default();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Batches that do not match the frames read as the rate they make over time. At 1×: 0.25 s
    /// frames bringing nothing, each followed by a 0.02 s frame bringing the 0.27 s of steps
    /// made meanwhile (a late batch), read within 15 % of 1× once a second has passed; the
    /// average of the frames' ratios would read about 6.8×. Then 0.25 s frames with the steps
    /// arriving as nothing and two frames' worth read 1× within the window's ripple.
    #[test]
    fn bunched_batches_read_as_the_rate_they_make() {
        let mut m = RealTimeMeter::default();
        for k in 0..8 {
            m.frame(0.0, 0.25);
            m.frame(0.27, 0.02);
            if k >= 4 {
                assert!((m.factor() - 1.0).abs() < 0.15, "{}", m.factor());
            }
        }
        for k in 0..12 {
            let sim = if k % 2 == 0 { 0.0 } else { 0.5 };
            m.frame(sim, 0.25);
            assert!((m.factor() - 1.0).abs() < 0.6, "{}", m.factor());
        }
        m.clear();
        assert_eq!(m.factor(), 0.0);
        m.frame(1.0, 0.1);
        assert!((m.factor() - 10.0).abs() < 1e-12);
    }

    #[test]
    fn a_steady_rate_reads_as_itself() {
        let mut f = FrameRate::default();
        for _ in 0..600 {
            f.frame(1.0 / 60.0);
        }
        assert!((f.fps() - 60.0).abs() < 1e-6);
        assert!(!f.is_slow());
    }

    #[test]
    fn slow_drawing_is_offered_after_three_seconds_and_not_before() {
        let mut f = FrameRate::default();
        // 5 frames per second: 0.2 s a frame, so 14 frames are 2.8 s and 15 are 3 s.
        for _ in 0..14 {
            f.frame(0.2);
        }
        assert!((f.fps() - 5.0).abs() < 1e-9);
        assert!(!f.is_slow(), "2.8 s of slow frames");
        f.frame(0.2);
        assert!(f.is_slow(), "3 s of slow frames");
        // Fast frames again: the rate recovers and the offer is withdrawn.
        for _ in 0..300 {
            f.frame(1.0 / 60.0);
        }
        assert!(f.fps() > SLOW_FPS && !f.is_slow());
    }

    #[test]
    fn a_long_pause_or_a_bad_interval_is_ignored() {
        let mut f = FrameRate::default();
        for _ in 0..120 {
            f.frame(1.0 / 60.0);
        }
        for dt in [10.0, 0.0, -1.0, f64::NAN, f64::INFINITY] {
            f.frame(dt);
        }
        assert!((f.fps() - 60.0).abs() < 1e-6 && !f.is_slow());
    }
}
