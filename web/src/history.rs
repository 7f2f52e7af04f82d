//! A fixed-size ring of recent channel samples for the live time-history plots. Memory is fixed
//! at construction; recording a sample allocates nothing.

/// The last `capacity` samples of every channel, recorded every `stride` simulation steps.
#[derive(Clone)]
pub struct History {
    channels: usize,
    capacity: usize,
    /// `capacity` rows of `channels` values, circular; `head` is the next row to write.
    data: Vec<f64>,
    head: usize,
    len: usize,
}

impl History {
    /// A history of `capacity` (≥ 1) rows of `channels` values.
    pub fn new(channels: usize, capacity: usize) -> Self {
        let capacity = capacity.max(1);
        Self {
            channels,
            capacity,
            data: vec![0.0; channels * capacity],
            head: 0,
            len: 0,
        }
    }

    /// Appends one row (one value per channel; extra values are ignored, missing ones are 0).
    pub fn push(&mut self, row: &[f64]) {
        let start = self.head * self.channels;
        let dst = &mut self.data[start..start + self.channels];
        let n = row.len().min(self.channels);
        dst[..n].copy_from_slice(&row[..n]);
        dst[n..].iter_mut().for_each(|v| *v = 0.0);
        self.head = (self.head + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
    }

    /// Forgets every row.
    pub fn clear(&mut self) {
        self.head = 0;
        self.len = 0;
    }

    /// Number of rows held.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether no row is held.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Row `i` in time order (0 = oldest).
    pub fn row(&self, i: usize) -> Option<&[f64]> {
        if i >= self.len {
            return None;
        }
        let slot = (self.head + self.capacity - self.len + i) % self.capacity;
        Some(&self.data[slot * self.channels..(slot + 1) * self.channels])
    }

    /// (x, y) points of channel `y` against channel `x`, oldest first, keeping rows with
    /// x ≥ `x_min`.
    pub fn series(&self, x: usize, y: usize, x_min: f64) -> Vec<[f64; 2]> {
        (0..self.len)
            .filter_map(|i| self.row(i))
            .filter(|r| r[x] >= x_min)
            .map(|r| [r[x], r[y]])
            .collect()
    }

    /// Like [`series`](Self::series), drawn with at most `max_points` points (≥ 2): the rows are
    /// taken in buckets, and each bucket gives its lowest and its highest point in time order,
    /// so an oscillation keeps its envelope instead of aliasing into a slower wave.
    pub fn series_at_most(
        &self,
        x: usize,
        y: usize,
        x_min: f64,
        max_points: usize,
    ) -> Vec<[f64; 2]> {
        let first = (0..self.len)
            .find(|&i| self.row(i).is_some_and(|r| r[x] >= x_min))
            .unwrap_or(self.len);
        let n = self.len - first;
        let buckets = (max_points / 2).max(1);
        if n <= 2 * buckets {
            return self.series(x, y, x_min);
        }
        let size = n.div_ceil(buckets);
        let mut out = Vec::with_capacity(2 * buckets);
        for start in (first..self.len).step_by(size) {
            let rows = (start..(start + size).min(self.len)).filter_map(|i| self.row(i));
            let (mut lo, mut hi) = ([0.0, f64::INFINITY], [0.0, f64::NEG_INFINITY]);
            for r in rows {
                if r[y] < lo[1] {
                    lo = [r[x], r[y]];
                }
                if r[y] > hi[1] {
                    hi = [r[x], r[y]];
                }
            }
            if !(lo[1].is_finite() && hi[1].is_finite()) {
                // Every value NaN or infinite: nothing to draw in this bucket.
                continue;
            }
            if lo[0] <= hi[0] {
                out.extend([lo, hi]);
            } else {
                out.extend([hi, lo]);
            }
        }
        out
    }

    /// The newest row.
    pub fn last(&self) -> Option<&[f64]> {
        self.len.checked_sub(1).and_then(|i| self.row(i))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_the_newest_rows_in_order() {
        let mut h = History::new(2, 3);
        for i in 0..5 {
            h.push(&[i as f64, 10.0 * i as f64]);
        }
        assert_eq!(h.len(), 3);
        assert_eq!(h.row(0), Some(&[2.0, 20.0][..]));
        assert_eq!(h.last(), Some(&[4.0, 40.0][..]));
        assert_eq!(h.series(0, 1, 3.0), vec![[3.0, 30.0], [4.0, 40.0]]);
        h.clear();
        assert!(h.is_empty());
    }

    #[test]
    fn a_decimated_series_keeps_the_envelope_in_time_order() {
        let mut h = History::new(2, 10_000);
        // 7 Hz sampled at 200 Hz for 10 s: 2000 rows, drawn with at most 100 points.
        for i in 0..2000 {
            let t = i as f64 / 200.0;
            h.push(&[t, (std::f64::consts::TAU * 7.0 * t).sin()]);
        }
        let pts = h.series_at_most(0, 1, 0.0, 100);
        assert!(pts.len() <= 100 && pts.len() >= 98, "{}", pts.len());
        assert!(pts.windows(2).all(|w| w[0][0] <= w[1][0]), "time order");
        // Each bucket of 40 rows spans 1.4 periods: its extremes are the sine's ±1 (to the
        // sampling: sin of the nearest of 200/7 samples per period to the crest).
        let crest = (std::f64::consts::PI * 7.0 / 200.0).cos();
        for pair in pts.chunks(2) {
            let (lo, hi) = (pair[0][1].min(pair[1][1]), pair[0][1].max(pair[1][1]));
            assert!(hi >= crest - 1e-12 && lo <= -crest + 1e-12, "{pair:?}");
        }
        // A bucket of infinite values draws nothing (no placeholder point at x = 0).
        let mut inf = History::new(2, 100);
        for i in 0..100 {
            inf.push(&[
                1.0 + i as f64,
                if i < 50 { f64::INFINITY } else { i as f64 },
            ]);
        }
        let pts = inf.series_at_most(0, 1, 0.0, 10);
        assert!(
            pts.iter().all(|p| p[0] >= 51.0 && p[1].is_finite()),
            "{pts:?}"
        );
        // Short series come back whole; the window start holds.
        assert_eq!(h.series_at_most(0, 1, 9.9, 100), h.series(0, 1, 9.9));
        assert!(h.series_at_most(0, 1, 5.0, 100)[0][0] >= 5.0);
    }
}
