//! Signal processing for vibration analysis: windows, the short-time Fourier transform
//! (batch and streaming), peak picking and order analysis of rotor run-ups.
//!
//! | symbol | meaning | unit |
//! |---|---|---|
//! | x[n] | real signal sample n | signal unit |
//! | fs | sample rate | Hz |
//! | L | window (frame) length | samples |
//! | hop | samples between frame starts; overlap = 1 − hop/L | samples |
//! | N | DFT length (N ≥ L, zero-padded) | samples |
//! | w[n] | periodic window, n = 0..L | – |
//! | Σw, Σw² | coherent and power sums of the window | – |
//! | ENBW | equivalent noise bandwidth L Σw² / (Σw)² | bins |
//! | X_k | DFT of the detrended, windowed frame, k = 0..=N/2 | signal unit |
//! | Δf | bin width fs / N | Hz |
//! | Ω | rotor speed | rad/s |
//! | θ | rotor angle ∫Ω dt | rad |
//! | k | order (per rev) | – |
//!
//! A column j covers samples j·hop .. j·hop + L and stands for the time of the window's
//! centroid. Magnitude columns are calibrated so that a sinusoid of amplitude A on a bin centre
//! reads A (2|X_k|/Σw); PSD columns so that Σ PSD Δf = Σ(w x)²/Σw² (Parseval).

pub mod colormap;
mod error;
mod order;
mod peaks;
mod real_fft;
mod scaling;
mod spectrogram;
mod stft;
mod streaming;
mod window;

#[cfg(test)]
mod tests;

pub use error::SignalError;
pub use order::{
    Campbell, OrderLine, OrderTrack, order_frequency, order_lines, track_order_interpolated,
};
pub use peaks::{Peak, find_peaks};
pub use scaling::{DB_FLOOR_POWER, Scaling};
pub use spectrogram::Spectrogram;
pub use stft::{Detrend, Stft, StftConfig, hop_from_overlap, sample_rate_from_times};
pub use streaming::StreamingSpectrogram;
pub use window::{FLAT_TOP_COEFFICIENTS, KAISER_BETA_MAX, Window, WindowStats, bessel_i0};
