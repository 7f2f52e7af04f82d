//! Peak picking in spectrum columns.

use super::scaling::Scaling;
use super::stft::Stft;
use rustfft::num_complex::Complex64;
use std::f64::consts::PI;

/// One spectral peak.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Peak {
    /// Index of the local-maximum bin.
    pub bin: usize,
    /// Interpolated peak frequency, Hz.
    pub frequency: f64,
    /// Interpolated peak value, in the column's scaling.
    pub amplitude: f64,
}

/// Values of a column on a logarithmic scale for interpolation (dB as is, linear values as ln).
fn log_value(v: f64, scaling: Scaling) -> Option<f64> {
    if scaling.is_db() {
        Some(v)
    } else if v > 0.0 {
        Some(v.ln())
    } else {
        None
    }
}

fn from_log(y: f64, scaling: Scaling) -> f64 {
    if scaling.is_db() { y } else { y.exp() }
}

/// The `max_peaks` largest local maxima of `column` (bin `k` at `k × bin_width` Hz), largest
/// first, each refined by a parabola through the peak bin and its two neighbors on a log scale
/// (dB values as they are, linear values by their logarithm, which is exact for a Gaussian
/// peak): offset p = ½ (y₋ − y₊) / (y₋ − 2y₀ + y₊) bins, value y₀ − ¼ (y₋ − y₊) p. Edge bins
/// are reported unrefined. A local maximum is strictly above its left neighbor and not below
/// its right one.
pub fn find_peaks(column: &[f64], bin_width: f64, scaling: Scaling, max_peaks: usize) -> Vec<Peak> {
    let n = column.len();
    let mut peaks: Vec<Peak> = Vec::new();
    for k in 0..n {
        let v = column[k];
        let left_ok = k == 0 || v > column[k - 1];
        let right_ok = k + 1 == n || v >= column[k + 1];
        if !(left_ok && right_ok) || n < 2 {
            continue;
        }
        let mut peak = Peak {
            bin: k,
            frequency: k as f64 * bin_width,
            amplitude: v,
        };
        if k > 0 && k + 1 < n {
            let ys = (
                log_value(column[k - 1], scaling),
                log_value(v, scaling),
                log_value(column[k + 1], scaling),
            );
            if let (Some(ym), Some(y0), Some(yp)) = ys {
                let curvature = ym - 2.0 * y0 + yp;
                if curvature < 0.0 {
                    let p = (0.5 * (ym - yp) / curvature).clamp(-0.5, 0.5);
                    peak.frequency = (k as f64 + p) * bin_width;
                    peak.amplitude = from_log(y0 - 0.25 * (ym - yp) * p, scaling);
                }
            }
        }
        peaks.push(peak);
    }
    peaks.sort_by(|a, b| b.amplitude.total_cmp(&a.amplitude));
    peaks.truncate(max_peaks);
    peaks
}

impl Stft {
    /// Normalized window response |Σ w[n] e^{−2πi δ n / N}| / Σ w at `delta_bins` bins from a
    /// sinusoid (1 at δ = 0): the scalloping curve of this window and zero-padding.
    pub fn window_response(&self, delta_bins: f64) -> f64 {
        let n = self.config().fft_length as f64;
        let step = Complex64::from_polar(1.0, -2.0 * PI * delta_bins / n);
        let mut phasor = Complex64::new(1.0, 0.0);
        let mut acc = Complex64::new(0.0, 0.0);
        for &w in self.window() {
            acc += phasor * w;
            phasor *= step;
        }
        acc.norm() / self.window_stats().sum
    }

    /// Refines the peak at `bin` of a column made with this plan, calibrated for a sinusoid:
    /// solves W(1 − δ) / W(δ) = a₊ / a₀ for the offset δ ∈ [0, ½] toward the larger neighbor
    /// (bisection on this window's own response W, see [`Stft::window_response`]) and divides
    /// the peak by W(δ), so an isolated sinusoid of amplitude A between bins reads A (in the
    /// column's scaling) at its true frequency, whatever the window. The image at negative
    /// frequency is neglected (fine a few bins above 0 Hz).
    pub fn refine_peak(&self, column: &[f64], bin: usize) -> Peak {
        let config = self.config();
        let df = config.bin_width();
        let scaling = config.scaling;
        let unrefined = Peak {
            bin,
            frequency: bin as f64 * df,
            amplitude: column.get(bin).copied().unwrap_or(0.0),
        };
        if bin == 0 || bin + 1 >= column.len() {
            return unrefined;
        }
        let amplitude = |v: f64| match scaling {
            Scaling::Magnitude => v,
            Scaling::Psd => v.max(0.0).sqrt(),
            Scaling::MagnitudeDb | Scaling::PsdDb => 10f64.powf(v / 20.0),
        };
        let a0 = amplitude(column[bin]);
        let (am, ap) = (amplitude(column[bin - 1]), amplitude(column[bin + 1]));
        let (neighbor, direction) = if ap >= am { (ap, 1.0) } else { (am, -1.0) };
        if a0 <= 0.0 || neighbor > a0 {
            return unrefined;
        }
        let ratio = neighbor / a0;
        let (mut lo, mut hi) = (0.0_f64, 0.5_f64);
        for _ in 0..48 {
            let mid = 0.5 * (lo + hi);
            let r = self.window_response(1.0 - mid) / self.window_response(mid);
            if r < ratio {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let delta = 0.5 * (lo + hi);
        let true_amplitude = a0 / self.window_response(delta);
        let value = match scaling {
            Scaling::Magnitude => true_amplitude,
            Scaling::Psd => true_amplitude * true_amplitude,
            Scaling::MagnitudeDb | Scaling::PsdDb => 20.0 * true_amplitude.log10(),
        };
        Peak {
            bin,
            frequency: (bin as f64 + direction * delta) * df,
            amplitude: value,
        }
    }

    /// The `max_peaks` largest peaks of a column made with this plan ([`find_peaks`]), each
    /// refined and calibrated by [`Stft::refine_peak`], largest first.
    pub fn calibrated_peaks(&self, column: &[f64], max_peaks: usize) -> Vec<Peak> {
        let scaling = self.config().scaling;
        let mut peaks: Vec<Peak> =
            find_peaks(column, self.config().bin_width(), scaling, max_peaks)
                .iter()
                .map(|p| self.refine_peak(column, p.bin))
                .collect();
        peaks.sort_by(|a, b| b.amplitude.total_cmp(&a.amplitude));
        peaks
    }
}
