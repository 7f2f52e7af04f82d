//! Short-time Fourier transform of a real signal with a plan made once.

use super::error::{SignalError, check_finite};
use super::real_fft::RealFft;
use super::scaling::{DB_FLOOR_POWER, Scaling};
use super::spectrogram::Spectrogram;
use super::window::{Window, WindowStats};

/// Trend removed from each frame before windowing.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Detrend {
    /// Leave the frame as it is.
    None,
    /// Subtract the frame mean.
    Mean,
    /// Subtract the least-squares straight line through the frame.
    Linear,
}

/// Hop (samples between frame starts) for a window of `length` samples overlapping by the
/// fraction `overlap` (`0 <= overlap < 1`): round(length (1 − overlap)), at least 1.
pub fn hop_from_overlap(length: usize, overlap: f64) -> Result<usize, SignalError> {
    if !(overlap.is_finite() && (0.0..1.0).contains(&overlap)) {
        return Err(SignalError::InvalidParameter {
            name: "overlap",
            value: overlap,
            allowed: "0 <= overlap < 1",
        });
    }
    Ok(((length as f64 * (1.0 - overlap)).round() as usize).max(1))
}

/// Parameters of a short-time Fourier transform.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StftConfig {
    /// Analysis window.
    pub window: Window,
    /// Window (frame) length L, samples (>= 1).
    pub length: usize,
    /// Samples between successive frame starts (>= 1).
    pub hop: usize,
    /// DFT length N >= L; frames are zero-padded to it. Bin width fs / N.
    pub fft_length: usize,
    /// Trend removed from each frame before windowing.
    pub detrend: Detrend,
    /// What the output values mean.
    pub scaling: Scaling,
    /// Sample rate fs, Hz (> 0).
    pub sample_rate: f64,
}

impl StftConfig {
    /// A configuration with hop L/2, no zero-padding, no detrending and [`Scaling::Magnitude`].
    pub fn new(window: Window, length: usize, sample_rate: f64) -> StftConfig {
        StftConfig {
            window,
            length,
            hop: (length / 2).max(1),
            fft_length: length,
            detrend: Detrend::None,
            scaling: Scaling::Magnitude,
            sample_rate,
        }
    }

    /// Sets the hop, samples.
    pub fn with_hop(mut self, hop: usize) -> StftConfig {
        self.hop = hop;
        self
    }

    /// Sets the hop from an overlap fraction (see [`hop_from_overlap`]).
    pub fn with_overlap(mut self, overlap: f64) -> Result<StftConfig, SignalError> {
        self.hop = hop_from_overlap(self.length, overlap)?;
        Ok(self)
    }

    /// Sets the DFT length (zero-padding), samples.
    pub fn with_fft_length(mut self, fft_length: usize) -> StftConfig {
        self.fft_length = fft_length;
        self
    }

    /// Sets the detrending.
    pub fn with_detrend(mut self, detrend: Detrend) -> StftConfig {
        self.detrend = detrend;
        self
    }

    /// Sets the scaling.
    pub fn with_scaling(mut self, scaling: Scaling) -> StftConfig {
        self.scaling = scaling;
        self
    }

    /// Checks every parameter against its allowed range.
    pub fn validate(&self) -> Result<(), SignalError> {
        self.window.validate()?;
        if self.length == 0 {
            return Err(SignalError::InvalidLength {
                name: "window length",
                value: self.length,
                allowed: ">= 1".into(),
            });
        }
        if self.hop == 0 {
            return Err(SignalError::InvalidLength {
                name: "hop",
                value: self.hop,
                allowed: ">= 1".into(),
            });
        }
        if self.fft_length < self.length {
            return Err(SignalError::InvalidLength {
                name: "fft length",
                value: self.fft_length,
                allowed: format!(">= window length {}", self.length),
            });
        }
        if !(self.sample_rate.is_finite() && self.sample_rate > 0.0) {
            return Err(SignalError::InvalidParameter {
                name: "sample rate",
                value: self.sample_rate,
                allowed: "finite and > 0 Hz",
            });
        }
        Ok(())
    }

    /// Number of one-sided frequency bins, N/2 + 1.
    pub fn bins(&self) -> usize {
        self.fft_length / 2 + 1
    }

    /// Bin width fs / N, Hz.
    pub fn bin_width(&self) -> f64 {
        self.sample_rate / self.fft_length as f64
    }

    /// Number of whole frames in `samples` samples (0 if the window does not fit).
    pub fn column_count(&self, samples: usize) -> usize {
        if samples < self.length || self.hop == 0 {
            0
        } else {
            (samples - self.length) / self.hop + 1
        }
    }
}

/// A planned STFT: the rustfft plan, the window, the per-bin calibration and all scratch, so that
/// computing a column allocates nothing.
pub struct Stft {
    config: StftConfig,
    window: Vec<f64>,
    stats: WindowStats,
    fft: RealFft,
    windowed: Vec<f64>,
    /// Per-bin factor turning |X_k|² into amplitude² or PSD.
    power_factor: Vec<f64>,
    /// Σ (n − c)² over the frame, c = (L − 1)/2, for the linear detrend.
    ramp_norm: f64,
}

impl Stft {
    /// Validates `config` and plans the transform.
    pub fn new(config: StftConfig) -> Result<Stft, SignalError> {
        config.validate()?;
        let window = config.window.coefficients(config.length)?;
        let stats = WindowStats::of(&window);
        let fft = RealFft::new(config.fft_length);
        let bins = config.bins();
        let n = config.fft_length;
        let power_factor = (0..bins)
            .map(|k| {
                let edge = k == 0 || (n.is_multiple_of(2) && k == n / 2);
                let one_sided = if edge { 1.0 } else { 2.0 };
                match config.scaling {
                    Scaling::Magnitude | Scaling::MagnitudeDb => {
                        let a = one_sided / stats.sum;
                        a * a
                    }
                    Scaling::Psd | Scaling::PsdDb => {
                        one_sided / (config.sample_rate * stats.sum_squares)
                    }
                }
            })
            .collect();
        let l = config.length as f64;
        Ok(Stft {
            config,
            window,
            stats,
            fft,
            windowed: vec![0.0; config.length],
            power_factor,
            ramp_norm: l * (l * l - 1.0) / 12.0,
        })
    }

    /// The configuration this plan was made for.
    pub fn config(&self) -> &StftConfig {
        &self.config
    }

    /// The window coefficients.
    pub fn window(&self) -> &[f64] {
        &self.window
    }

    /// The window's calibration constants.
    pub fn window_stats(&self) -> &WindowStats {
        &self.stats
    }

    /// Bin frequencies k fs / N, Hz, k = 0..=N/2.
    pub fn frequencies(&self) -> Vec<f64> {
        let df = self.config.bin_width();
        (0..self.config.bins()).map(|k| k as f64 * df).collect()
    }

    /// Time a column stands for, measured from its frame's first sample: the window centroid
    /// Σ n w[n] / Σ w[n] over fs, s (L/2 fs⁻¹ for Hann, (L − 1)/2 fs⁻¹ for rectangular).
    pub fn column_time_offset(&self) -> f64 {
        self.stats.centroid / self.config.sample_rate
    }

    /// Time of column `j` for a signal whose first sample is at `start_time`, s.
    pub fn column_time(&self, j: usize, start_time: f64) -> f64 {
        start_time + ((j * self.config.hop) as f64 + self.stats.centroid) / self.config.sample_rate
    }

    /// One column from one frame of exactly L samples into `out` (N/2 + 1 values). No allocation.
    pub fn process_frame(&mut self, frame: &[f64], out: &mut [f64]) -> Result<(), SignalError> {
        if frame.len() != self.config.length {
            return Err(SignalError::LengthMismatch {
                name: "frame",
                expected: self.config.length,
                found: frame.len(),
            });
        }
        if out.len() != self.config.bins() {
            return Err(SignalError::LengthMismatch {
                name: "column output",
                expected: self.config.bins(),
                found: out.len(),
            });
        }
        check_finite("frame", frame)?;
        self.column(frame, out);
        Ok(())
    }

    /// Offset and slope of the trend removed from `frame`: x̃[n] = x[n] − offset − slope·n.
    fn trend(&self, frame: &[f64]) -> (f64, f64) {
        let l = self.config.length as f64;
        match self.config.detrend {
            Detrend::None => (0.0, 0.0),
            Detrend::Mean => (frame.iter().sum::<f64>() / l, 0.0),
            Detrend::Linear => {
                let c = 0.5 * (l - 1.0);
                let mut sum = 0.0;
                let mut moment = 0.0;
                for (n, &x) in frame.iter().enumerate() {
                    sum += x;
                    moment += (n as f64 - c) * x;
                }
                let slope = if self.ramp_norm > 0.0 {
                    moment / self.ramp_norm
                } else {
                    0.0
                };
                (sum / l - slope * c, slope)
            }
        }
    }

    /// Detrends and windows `frame` into the scratch buffer (lengths checked by the caller).
    pub(crate) fn prepare(&mut self, frame: &[f64]) {
        let (offset, slope) = self.trend(frame);
        if slope == 0.0 {
            for ((y, &x), &w) in self.windowed.iter_mut().zip(frame).zip(&self.window) {
                *y = (x - offset) * w;
            }
            return;
        }
        for (n, ((y, &x), &w)) in self
            .windowed
            .iter_mut()
            .zip(frame)
            .zip(&self.window)
            .enumerate()
        {
            *y = (x - offset - slope * n as f64) * w;
        }
    }

    /// The detrended, windowed frame of the last column computed.
    pub(crate) fn windowed(&self) -> &[f64] {
        &self.windowed
    }

    /// Column computation without checks: detrend and window into scratch, then the real FFT
    /// with the scaling fused into its untangling loop.
    pub(crate) fn column(&mut self, frame: &[f64], out: &mut [f64]) {
        self.prepare(frame);
        let input = &self.windowed;
        let bins = self.power_factor.len();
        let factor = &self.power_factor[..bins];
        let out = &mut out[..bins];
        match self.config.scaling {
            Scaling::Magnitude => self.fft.process_fn(input, |k, x| {
                out[k] = (x.norm_sqr() * factor[k]).sqrt();
            }),
            Scaling::Psd => self.fft.process_fn(input, |k, x| {
                out[k] = x.norm_sqr() * factor[k];
            }),
            Scaling::MagnitudeDb | Scaling::PsdDb => self.fft.process_fn(input, |k, x| {
                out[k] = 10.0 * (x.norm_sqr() * factor[k]).max(DB_FLOOR_POWER).log10();
            }),
        }
    }

    /// Spectrogram of `signal` (first sample at `start_time`, s): one column per whole frame,
    /// frame j starting at sample j·hop. Allocates the result only.
    pub fn spectrogram(
        &mut self,
        signal: &[f64],
        start_time: f64,
    ) -> Result<Spectrogram, SignalError> {
        let mut out = Spectrogram::empty(self.config.scaling);
        self.spectrogram_into(signal, start_time, &mut out)?;
        Ok(out)
    }

    /// [`Stft::spectrogram`] into an existing spectrogram, reusing its memory: no allocation
    /// when `out` already held a spectrogram at least as large (e.g. recomputing after a
    /// parameter change). On error `out` is left unchanged.
    pub fn spectrogram_into(
        &mut self,
        signal: &[f64],
        start_time: f64,
        out: &mut Spectrogram,
    ) -> Result<(), SignalError> {
        self.check_signal(signal)?;
        let columns = self.config.column_count(signal.len());
        let bins = self.config.bins();
        let length = self.config.length;
        let hop = self.config.hop;
        let df = self.config.bin_width();
        let (times, frequencies, scaling, values) = out.parts_mut();
        *scaling = self.config.scaling;
        frequencies.clear();
        frequencies.extend((0..bins).map(|k| k as f64 * df));
        times.clear();
        times.extend((0..columns).map(|j| self.column_time(j, start_time)));
        values.resize(columns * bins, 0.0);
        for (j, column) in values.chunks_exact_mut(bins).enumerate() {
            let start = j * hop;
            self.column(&signal[start..start + length], column);
        }
        Ok(())
    }

    /// Checks a signal for length and finiteness.
    pub(crate) fn check_signal(&self, signal: &[f64]) -> Result<(), SignalError> {
        if signal.is_empty() {
            return Err(SignalError::TooShort {
                name: "signal",
                found: 0,
                minimum: self.config.length,
            });
        }
        if signal.len() < self.config.length {
            return Err(SignalError::WindowLongerThanSignal {
                window: self.config.length,
                signal: signal.len(),
            });
        }
        check_finite("signal", signal)
    }

    /// Window-weighted mean Σ w[n] c[j·hop + n] / Σ w of a channel `c` sampled with the signal,
    /// one value per column (e.g. the rotor speed each column stands for).
    pub fn frame_means(&self, channel: &[f64]) -> Result<Vec<f64>, SignalError> {
        self.check_signal(channel)?;
        let columns = self.config.column_count(channel.len());
        let hop = self.config.hop;
        Ok((0..columns)
            .map(|j| {
                let frame = &channel[j * hop..j * hop + self.config.length];
                frame
                    .iter()
                    .zip(&self.window)
                    .map(|(c, w)| c * w)
                    .sum::<f64>()
                    / self.stats.sum
            })
            .collect())
    }
}

/// Sample rate of uniformly spaced sample `times` (s): 1 / mean step, after checking that every
/// step deviates from the mean step by at most `relative_tolerance` × mean step.
pub fn sample_rate_from_times(times: &[f64], relative_tolerance: f64) -> Result<f64, SignalError> {
    if times.len() < 2 {
        return Err(SignalError::TooShort {
            name: "time",
            found: times.len(),
            minimum: 2,
        });
    }
    check_finite("time", times)?;
    let expected = (times[times.len() - 1] - times[0]) / (times.len() - 1) as f64;
    let tolerance = relative_tolerance.abs() * expected.abs();
    if expected <= 0.0 {
        return Err(SignalError::NonUniformTime {
            index: 1,
            step: times[1] - times[0],
            expected,
            tolerance,
        });
    }
    for (i, pair) in times.windows(2).enumerate() {
        let step = pair[1] - pair[0];
        if (step - expected).abs() > tolerance {
            return Err(SignalError::NonUniformTime {
                index: i + 1,
                step,
                expected,
                tolerance,
            });
        }
    }
    Ok(1.0 / expected)
}
