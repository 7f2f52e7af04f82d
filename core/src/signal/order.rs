//! Order analysis of run-ups: order lines, order tracking and the Campbell (waterfall) table.

use super::error::{SignalError, check_finite};
use super::scaling::Scaling;
use super::spectrogram::Spectrogram;
use super::stft::Stft;
use rustfft::num_complex::Complex64;
use std::f64::consts::PI;

/// The frequency of order `order` (per rev) at rotor speed `speed` (rad/s): k Ω / 2π, Hz.
pub fn order_frequency(order: f64, speed: f64) -> f64 {
    order * speed / (2.0 * PI)
}

fn check_order(order: f64) -> Result<(), SignalError> {
    if order.is_finite() && order > 0.0 {
        Ok(())
    } else {
        Err(SignalError::InvalidParameter {
            name: "order",
            value: order,
            allowed: "finite and > 0 (per rev)",
        })
    }
}

/// One order line: the frequency of k/rev at each column.
#[derive(Clone, Debug, PartialEq)]
pub struct OrderLine {
    /// Order k, per rev (1 for 1/rev, N_b for blade passage, k × gearing for a tail rotor).
    pub order: f64,
    /// Column times, s.
    pub times: Vec<f64>,
    /// Rotor speed at each column, rad/s.
    pub speeds: Vec<f64>,
    /// k Ω / 2π at each column, Hz.
    pub frequencies: Vec<f64>,
}

/// Order lines k·Ω(t)/2π for each of `orders`, from the rotor speed `speeds` (rad/s) at
/// `times` (s), e.g. the column times and [`Stft::frame_means`] of the speed channel.
pub fn order_lines(
    times: &[f64],
    speeds: &[f64],
    orders: &[f64],
) -> Result<Vec<OrderLine>, SignalError> {
    if speeds.len() != times.len() {
        return Err(SignalError::LengthMismatch {
            name: "speed channel",
            expected: times.len(),
            found: speeds.len(),
        });
    }
    check_finite("speed channel", speeds)?;
    orders
        .iter()
        .map(|&order| {
            check_order(order)?;
            Ok(OrderLine {
                order,
                times: times.to_vec(),
                speeds: speeds.to_vec(),
                frequencies: speeds.iter().map(|&s| order_frequency(order, s)).collect(),
            })
        })
        .collect()
}

/// Amplitude along one order.
#[derive(Clone, Debug, PartialEq)]
pub struct OrderTrack {
    /// Order k, per rev.
    pub order: f64,
    /// Column times, s.
    pub times: Vec<f64>,
    /// Rotor speed at each column, rad/s.
    pub speeds: Vec<f64>,
    /// k Ω / 2π at each column, Hz.
    pub frequencies: Vec<f64>,
    /// Amplitude of the order at each column; None where its frequency lies outside the
    /// spectrum (above Nyquist or below 0).
    pub amplitudes: Vec<Option<f64>>,
}

/// Order tracking by interpolation: the spectrogram value at k Ω/2π in each column, linear
/// between the two nearest bins, in the spectrogram's own scaling. `column_speeds` (rad/s) holds
/// one speed per column. Off-bin frequencies suffer the window's scalloping loss (up to 1.42 dB
/// for Hann, < 0.01 dB for flat-top), so use a flat-top spectrogram or [`Stft::track_order`].
pub fn track_order_interpolated(
    spectrogram: &Spectrogram,
    column_speeds: &[f64],
    order: f64,
) -> Result<OrderTrack, SignalError> {
    check_order(order)?;
    let times = spectrogram.times();
    let line = order_lines(times, column_speeds, &[order])?
        .pop()
        .expect("one order in, one line out");
    let amplitudes = line
        .frequencies
        .iter()
        .enumerate()
        .map(|(j, &f)| spectrogram.value_at(j, f))
        .collect();
    Ok(OrderTrack {
        order,
        times: line.times,
        speeds: line.speeds,
        frequencies: line.frequencies,
        amplitudes,
    })
}

impl Stft {
    /// Order tracking by synchronous demodulation in the rotor angle: with θ(t) = ∫Ω dt
    /// (trapezoidal rule on the samples of `speed`, rad/s), each frame gives
    /// A_j = 2 |Σ_n w[n] x̃[j·hop + n] e^{−i k θ[j·hop + n]}| / Σ w, x̃ the detrended signal.
    /// For x = A cos(k θ + φ) this is A exactly up to the leakage of the image at 2kθ, however
    /// fast Ω changes within the frame, so a run-up does not smear the order as it smears the
    /// STFT bins. Amplitudes are in signal units whatever the scaling; they are meaningful
    /// where k Ω/2π exceeds a few bin widths. Frequencies above Nyquist give None.
    pub fn track_order(
        &mut self,
        signal: &[f64],
        speed: &[f64],
        order: f64,
        start_time: f64,
    ) -> Result<OrderTrack, SignalError> {
        check_order(order)?;
        self.check_signal(signal)?;
        if speed.len() != signal.len() {
            return Err(SignalError::LengthMismatch {
                name: "speed channel",
                expected: signal.len(),
                found: speed.len(),
            });
        }
        check_finite("speed channel", speed)?;
        let config = *self.config();
        let dt = 1.0 / config.sample_rate;
        let mut angle = 0.0;
        let mut phasors = Vec::with_capacity(signal.len());
        for n in 0..speed.len() {
            if n > 0 {
                angle += 0.5 * (speed[n - 1] + speed[n]) * dt;
            }
            phasors.push(Complex64::from_polar(1.0, -order * angle));
        }
        let speeds = self.frame_means(speed)?;
        let columns = speeds.len();
        let nyquist = 0.5 * config.sample_rate;
        let sum = self.window_stats().sum;
        let mut amplitudes = Vec::with_capacity(columns);
        let mut frequencies = Vec::with_capacity(columns);
        let mut times = Vec::with_capacity(columns);
        for (j, &s) in speeds.iter().enumerate() {
            let start = j * config.hop;
            let frequency = order_frequency(order, s);
            self.prepare(&signal[start..start + config.length]);
            let acc: Complex64 = self
                .windowed()
                .iter()
                .zip(&phasors[start..start + config.length])
                .map(|(&x, p)| p * x)
                .sum();
            let valid = (0.0..=nyquist).contains(&frequency);
            amplitudes.push(valid.then(|| 2.0 * acc.norm() / sum));
            frequencies.push(frequency);
            times.push(self.column_time(j, start_time));
        }
        Ok(OrderTrack {
            order,
            times,
            speeds,
            frequencies,
            amplitudes,
        })
    }
}

/// A Campbell (waterfall) table: spectra against rotor speed.
#[derive(Clone, Debug, PartialEq)]
pub struct Campbell {
    /// Mean rotor speed of the columns in each row, rad/s, increasing.
    pub speeds: Vec<f64>,
    /// Bin frequencies, Hz.
    pub frequencies: Vec<f64>,
    /// Scaling of the values (that of the spectrogram).
    pub scaling: Scaling,
    /// Row by row (one row per speed), the peak-hold (largest) value of each bin over the
    /// spectrogram columns whose speed fell in that row's speed interval.
    pub values: Vec<f64>,
}

impl Campbell {
    /// Row `i` (one value per frequency).
    pub fn row(&self, i: usize) -> Option<&[f64]> {
        let n = self.frequencies.len();
        self.values.get(i * n..(i + 1) * n)
    }

    /// Builds the table from a spectrogram and one rotor speed per column (rad/s), in
    /// `n_rows` equal speed intervals between the smallest and largest speed; intervals with no
    /// column are left out. Peak hold keeps an order's level even when several columns share
    /// an interval.
    pub fn from_spectrogram(
        spectrogram: &Spectrogram,
        column_speeds: &[f64],
        n_rows: usize,
    ) -> Result<Campbell, SignalError> {
        if n_rows == 0 {
            return Err(SignalError::InvalidLength {
                name: "speed rows",
                value: 0,
                allowed: ">= 1".into(),
            });
        }
        let columns = spectrogram.n_columns();
        if column_speeds.len() != columns {
            return Err(SignalError::LengthMismatch {
                name: "speed channel",
                expected: columns,
                found: column_speeds.len(),
            });
        }
        if columns == 0 {
            return Err(SignalError::TooShort {
                name: "spectrogram",
                found: 0,
                minimum: 1,
            });
        }
        check_finite("speed channel", column_speeds)?;
        let lo = column_speeds.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = column_speeds
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max);
        let width = (hi - lo) / n_rows as f64;
        let bins = spectrogram.n_frequencies();
        let mut held = vec![f64::NEG_INFINITY; n_rows * bins];
        let mut speed_sum = vec![0.0; n_rows];
        let mut count = vec![0usize; n_rows];
        for (j, &s) in column_speeds.iter().enumerate() {
            let row = if width > 0.0 {
                (((s - lo) / width) as usize).min(n_rows - 1)
            } else {
                0
            };
            speed_sum[row] += s;
            count[row] += 1;
            let column = spectrogram.column(j).expect("j is below the column count");
            for (h, &v) in held[row * bins..(row + 1) * bins].iter_mut().zip(column) {
                *h = h.max(v);
            }
        }
        let mut speeds = Vec::new();
        let mut values = Vec::new();
        for row in 0..n_rows {
            if count[row] > 0 {
                speeds.push(speed_sum[row] / count[row] as f64);
                values.extend_from_slice(&held[row * bins..(row + 1) * bins]);
            }
        }
        Ok(Campbell {
            speeds,
            frequencies: spectrogram.frequencies().to_vec(),
            scaling: spectrogram.scaling(),
            values,
        })
    }
}
