//! The spectrogram: a time × frequency table of one scaling.

use super::error::SignalError;
use super::scaling::{DB_FLOOR_POWER, Scaling};

/// A spectrogram: `n_columns` columns (times) of `n_frequencies` values each, stored column by
/// column.
#[derive(Clone, Debug, PartialEq)]
pub struct Spectrogram {
    times: Vec<f64>,
    frequencies: Vec<f64>,
    scaling: Scaling,
    values: Vec<f64>,
}

impl Spectrogram {
    /// Assembles a spectrogram; `values.len()` must be `times.len() × frequencies.len()`, column
    /// by column, and `frequencies` must be uniformly spaced from 0 (as an STFT gives).
    pub fn from_parts(
        times: Vec<f64>,
        frequencies: Vec<f64>,
        scaling: Scaling,
        values: Vec<f64>,
    ) -> Result<Spectrogram, SignalError> {
        let expected = times.len() * frequencies.len();
        if values.len() != expected {
            return Err(SignalError::LengthMismatch {
                name: "spectrogram values",
                expected,
                found: values.len(),
            });
        }
        Ok(Spectrogram {
            times,
            frequencies,
            scaling,
            values,
        })
    }

    /// An empty spectrogram (no columns, no bins), to be filled by
    /// [`Stft::spectrogram_into`](crate::signal::Stft::spectrogram_into).
    pub fn empty(scaling: Scaling) -> Spectrogram {
        Spectrogram {
            times: Vec::new(),
            frequencies: Vec::new(),
            scaling,
            values: Vec::new(),
        }
    }

    /// Mutable parts for refilling in place: times, frequencies, scaling, values.
    pub(crate) fn parts_mut(
        &mut self,
    ) -> (&mut Vec<f64>, &mut Vec<f64>, &mut Scaling, &mut Vec<f64>) {
        (
            &mut self.times,
            &mut self.frequencies,
            &mut self.scaling,
            &mut self.values,
        )
    }

    /// Column times, s.
    pub fn times(&self) -> &[f64] {
        &self.times
    }

    /// Bin frequencies, Hz.
    pub fn frequencies(&self) -> &[f64] {
        &self.frequencies
    }

    /// What the values mean.
    pub fn scaling(&self) -> Scaling {
        self.scaling
    }

    /// Number of columns (times).
    pub fn n_columns(&self) -> usize {
        self.times.len()
    }

    /// Number of frequency bins per column.
    pub fn n_frequencies(&self) -> usize {
        self.frequencies.len()
    }

    /// Bin width, Hz (0 with fewer than two bins).
    pub fn bin_width(&self) -> f64 {
        if self.frequencies.len() < 2 {
            0.0
        } else {
            self.frequencies[1] - self.frequencies[0]
        }
    }

    /// All values, column by column.
    pub fn values(&self) -> &[f64] {
        &self.values
    }

    /// Column `j` (None past the end).
    pub fn column(&self, j: usize) -> Option<&[f64]> {
        let n = self.frequencies.len();
        self.values.get(j * n..(j + 1) * n)
    }

    /// Value at column `j`, bin `k`.
    pub fn value(&self, j: usize, k: usize) -> Option<f64> {
        if k >= self.frequencies.len() {
            return None;
        }
        self.values.get(j * self.frequencies.len() + k).copied()
    }

    /// Value of column `j` at `frequency` (Hz) by linear interpolation between the two nearest
    /// bins; None outside [0, f_max] or past the last column.
    pub fn value_at(&self, j: usize, frequency: f64) -> Option<f64> {
        let column = self.column(j)?;
        let df = self.bin_width();
        let last = self.frequencies.last().copied()?;
        if !(frequency.is_finite() && frequency >= 0.0 && frequency <= last) || df <= 0.0 {
            return None;
        }
        let x = (frequency - self.frequencies[0]) / df;
        let k = (x.floor() as usize).min(column.len().saturating_sub(2));
        let t = x - k as f64;
        Some(column[k] * (1.0 - t) + column[k + 1] * t)
    }

    /// Smallest and largest value (None when empty).
    pub fn range(&self) -> Option<(f64, f64)> {
        let mut it = self.values.iter().copied();
        let first = it.next()?;
        Some(it.fold((first, first), |(lo, hi), v| (lo.min(v), hi.max(v))))
    }

    /// The same spectrogram in dB: 20 log10 of magnitudes, 10 log10 of PSDs, floored at
    /// [`DB_FLOOR_POWER`] (−300 dB); a dB spectrogram is returned unchanged.
    pub fn to_db(&self) -> Spectrogram {
        let values = match self.scaling {
            Scaling::MagnitudeDb | Scaling::PsdDb => self.values.clone(),
            Scaling::Magnitude => self
                .values
                .iter()
                .map(|a| 10.0 * (a * a).max(DB_FLOOR_POWER).log10())
                .collect(),
            Scaling::Psd => self
                .values
                .iter()
                .map(|p| 10.0 * p.max(DB_FLOOR_POWER).log10())
                .collect(),
        };
        Spectrogram {
            times: self.times.clone(),
            frequencies: self.frequencies.clone(),
            scaling: self.scaling.to_db(),
            values,
        }
    }
}
