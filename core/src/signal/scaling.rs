//! What a spectrogram value means (amplitude or power density, linear or dB) and the dB floor:
//! shared by the STFT that computes values and the spectrogram that holds them.

/// Power floor under the dB scalings: 10 log10(1e-30) = −300 dB, so silence stays finite.
pub const DB_FLOOR_POWER: f64 = 1e-30;

/// What one spectrogram value means.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scaling {
    /// One-sided amplitude spectrum, signal units: a sinusoid of amplitude A centred on a bin reads A
    /// (2|X_k| / Σw, DC and Nyquist |X_k| / Σw).
    Magnitude,
    /// [`Scaling::Magnitude`] in dB re 1 signal unit: 20 log10(A).
    MagnitudeDb,
    /// One-sided power spectral density, signal²/Hz: 2|X_k|² / (fs Σw²) (DC and Nyquist not
    /// doubled), so that Σ_k PSD_k Δf = Σ (w x)² / Σ w² (Parseval).
    Psd,
    /// [`Scaling::Psd`] in dB re 1 signal²/Hz: 10 log10(PSD).
    PsdDb,
}

impl Scaling {
    /// Whether values are in dB.
    pub fn is_db(&self) -> bool {
        matches!(self, Scaling::MagnitudeDb | Scaling::PsdDb)
    }

    /// The dB form of this scaling.
    pub fn to_db(&self) -> Scaling {
        match self {
            Scaling::Magnitude | Scaling::MagnitudeDb => Scaling::MagnitudeDb,
            Scaling::Psd | Scaling::PsdDb => Scaling::PsdDb,
        }
    }

    /// Unit of a value, for labels ("" is the signal's own unit).
    pub fn unit_label(&self) -> &'static str {
        match self {
            Scaling::Magnitude => "amplitude",
            Scaling::MagnitudeDb => "dB re 1",
            Scaling::Psd => "PSD (unit²/Hz)",
            Scaling::PsdDb => "dB re 1 unit²/Hz",
        }
    }
}
