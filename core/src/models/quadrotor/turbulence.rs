//! Turbulence as a first-order Gauss–Markov process per world axis: τ ẇ = −w + σ √(2τ) ξ(t),
//! the Dryden longitudinal spectrum Φ(ω) = σ² 2τ/(1 + τ²ω²) with τ = L/V, used for all three
//! axes (Dryden's lateral and vertical forms are second order; RotorLab keeps one form so that a
//! hovering vehicle, with no airspeed V to turn a length L into a time, has one parameter, the
//! correlation time τ). Its stationary variance is σ² and its autocorrelation e^(−|Δt|/τ).
//!
//! The white noise ξ is deterministic: over each interval [kΔ, (k+1)Δ) of [`NOISE_STEP`] it holds
//! a standard normal sample, scaled by 1/√Δ so that its spectral density is 1, drawn from a hash
//! of (seed, k, axis). So a run is a pure function of the scenario (same seed, same gusts, in the
//! page and the CLI), the derivative a pure function of (t, x), and RK4 integrates it as it would
//! any input held over its interval.

/// Interval over which the noise holds one sample, s (much shorter than any useful τ).
pub const NOISE_STEP: f64 = 0.01;

/// SplitMix64: a 64-bit mix with full avalanche (Steele, Lea & Flood 2014).
fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// A uniform number in (0, 1) from a hash.
fn uniform(h: u64) -> f64 {
    ((h >> 11) as f64 + 0.5) / (1u64 << 53) as f64
}

/// The standard normal sample of interval `k` on `axis` (0, 1, 2) for `seed` (Box–Muller).
pub fn normal(seed: u64, k: i64, axis: u64) -> f64 {
    let h = splitmix64(seed ^ splitmix64((k as u64).wrapping_mul(3).wrapping_add(axis)));
    let (u1, u2) = (uniform(h), uniform(splitmix64(h)));
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}

/// White noise of unit spectral density on `axis` at time t (held over each [`NOISE_STEP`]).
pub fn white(seed: u64, t: f64, axis: u64) -> f64 {
    let k = (t / NOISE_STEP).floor() as i64;
    normal(seed, k, axis) / NOISE_STEP.sqrt()
}

/// ẇ of the turbulence component w on `axis` at time t: (−w + σ √(2τ) ξ(t))/τ, m/s².
pub fn rate(w: f64, sigma: f64, tau: f64, seed: u64, t: f64, axis: u64) -> f64 {
    (-w + sigma * (2.0 * tau).sqrt() * white(seed, t, axis)) / tau
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_noise_is_standard_normal_and_the_same_for_the_same_seed() {
        let n = 100_000;
        let xs: Vec<f64> = (0..n).map(|k| normal(7, k, 1)).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
        // Standard errors: 1/√n for the mean, √(2/n) for the variance.
        assert!(mean.abs() < 4.0 / (n as f64).sqrt(), "mean {mean}");
        assert!(
            (var - 1.0).abs() < 4.0 * (2.0 / n as f64).sqrt(),
            "variance {var}"
        );
        let lag1: f64 = xs.windows(2).map(|w| w[0] * w[1]).sum::<f64>() / n as f64;
        assert!(
            lag1.abs() < 4.0 / (n as f64).sqrt(),
            "neighbours correlate: {lag1}"
        );
        assert_eq!(normal(7, 123, 2), normal(7, 123, 2));
        assert_ne!(normal(7, 123, 2), normal(8, 123, 2));
        assert_ne!(normal(7, 123, 2), normal(7, 123, 1));
    }

    #[test]
    fn the_process_has_variance_sigma_squared_and_correlation_time_tau() {
        let (sigma, tau, dt) = (1.5, 0.5, 1e-3);
        let steps = 2_000_000; // 2000 s: 4000 correlation times
        let mut w = 0.0;
        let lag = (tau / dt) as usize;
        let mut history = vec![0.0; lag + 1];
        let (mut sum2, mut cross, mut count) = (0.0, 0.0, 0.0);
        for i in 0..steps {
            let t = i as f64 * dt;
            // Forward Euler within a held noise interval is exact enough at dt ≪ τ.
            w += dt * rate(w, sigma, tau, 42, t, 0);
            history[i % (lag + 1)] = w;
            if i > 10 * lag {
                let before = history[(i + 1) % (lag + 1)];
                sum2 += w * w;
                cross += w * before;
                count += 1.0;
            }
        }
        let var = sum2 / count;
        let rho = cross / sum2;
        // 4000 independent stretches: about 2 % standard error on the variance.
        assert!(
            (var - sigma * sigma).abs() < 0.1 * sigma * sigma,
            "variance {var}"
        );
        assert!((rho - (-1.0_f64).exp()).abs() < 0.05, "ρ(τ) = {rho}");
    }
}
