//! Floquet analysis of a periodic system: the monodromy matrix over one period, characteristic
//! multipliers and exponents, a stability verdict, and the frequency of each exponent resolved
//! modulo Ω from the harmonic content of its periodic eigenfunction.
//!
//! Method: the monodromy matrix Φ(T) is the central finite difference of the RK4 flow map,
//! column j = (φ_T(x₀ ⊕ h e_j) ⊖ φ_T(x₀) − φ_T(x₀ ⊕ −h e_j) ⊖ φ_T(x₀)) / 2h, taken in the tangent
//! space; the same difference at M sample times gives Φ(t_s). (Equivalent to integrating the
//! variational equations with a finite-difference Jacobian, to O(h²).)
//!
//! | symbol | meaning | unit |
//! |---|---|---|
//! | T = 2π/Ω | period | s |
//! | μ_k | characteristic multiplier, eigenvalue of Φ(T) | – |
//! | η_k = ln μ_k / T | characteristic exponent; Im η_k known modulo Ω | 1/s |
//! | p_k(t) = e^{−η_k t} Φ(t) w_k | periodic part of Floquet solution k | – |
//! | P_h | Fourier coefficient h of p_k over one period | – |
//! | h* | dominant harmonic; resolved frequency Im η_k + h* Ω | rad/s |

use super::{
    AnalysisError, C64, DofInfo, Linearizable, MbcTransform, Mode, eigen_decomposition,
    linear_model::rows,
};
use super::{linearize::check_state, modes::mode_names, state_jacobian};
use crate::integrate::Rk4;
use crate::models::DofRole;
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

/// Options of [`floquet`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FloquetOptions {
    /// Period T, s (2π/Ω for a rotor at speed Ω).
    pub period: f64,
    /// RK4 steps per period (a multiple of `samples`). Default 512.
    pub steps: usize,
    /// Sample times per period for the harmonic analysis. Default 64.
    pub samples: usize,
    /// Relative perturbation of the flow-map difference. Default 1e-6.
    pub rel_step: f64,
    /// Rotor whose blade DOFs are put into multi-blade coordinates before the harmonic
    /// analysis (so frequencies are fixed-frame), when it has N ≥ 3 blades. Default Some(0).
    pub mbc_rotor: Option<usize>,
    /// Share of the dominant harmonic below which the resolved frequency is flagged ambiguous.
    /// Default 0.5.
    pub ambiguity_share: f64,
}

impl FloquetOptions {
    /// Defaults for period T (s).
    pub fn new(period: f64) -> Self {
        Self {
            period,
            steps: 512,
            samples: 64,
            rel_step: 1e-6,
            mbc_rotor: Some(0),
            ambiguity_share: 0.5,
        }
    }
}

/// Stability verdict from the multipliers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Every \|μ\| < 1 − tol.
    Stable,
    /// No \|μ\| > 1 + tol, but some on the unit circle (rigid-body or neutral modes).
    Marginal,
    /// Some \|μ\| > 1 + tol.
    Unstable,
}

/// One Floquet mode: the exponent as a [`Mode`] (with the resolved frequency), its multiplier
/// and how well the frequency is determined.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FloquetMode {
    /// The trivial mode of an autonomous periodic orbit (multiplier 1, a shift of phase along
    /// it): reported, and left out of the verdict and of the largest multiplier.
    #[serde(default)]
    pub along_orbit: bool,
    /// With two rotors or more under speed loops, the phase of one against the others
    /// (multiplier 1, led by a hub rotation): every shift of it is another periodic orbit, so it
    /// is neutral by construction: reported, and left out of the verdict as
    /// [`along_orbit`](Self::along_orbit) is.
    #[serde(default)]
    pub rotor_phase: bool,
    /// The exponent with the resolved imaginary part, as a mode (re, im, freq, ζ, label).
    #[serde(flatten)]
    pub mode: Mode,
    /// Real part of the multiplier μ.
    pub multiplier_re: f64,
    /// Imaginary part of the multiplier μ.
    pub multiplier_im: f64,
    /// \|μ\|.
    pub multiplier_abs: f64,
    /// Principal exponent imaginary part arg(μ)/T, in (−Ω/2, Ω/2], rad/s.
    pub principal_im: f64,
    /// Harmonic h* added: im = principal_im + h*·Ω.
    pub harmonic: i64,
    /// Energy share of that harmonic in the periodic eigenfunction, 0..1.
    pub harmonic_share: f64,
    /// True when no harmonic dominates (share below the threshold): the frequency is then
    /// only known modulo Ω.
    pub ambiguous: bool,
}

/// Result of [`floquet`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FloquetResult {
    /// Period T, s.
    pub period: f64,
    /// Fundamental frequency Ω = 2π/T, rad/s.
    pub omega: f64,
    /// Revolutions of the analysed rotor in one period (several when a second rotor's speed is
    /// not a whole multiple of the first's: a tail rotor geared 5.25:1 repeats after 4); 0 when
    /// no rotor sets the period.
    #[serde(default)]
    pub revolutions: usize,
    /// Monodromy matrix Φ(T) in the tangent space.
    #[serde(with = "rows")]
    pub monodromy: DMatrix<f64>,
    /// The modes, sorted by frequency.
    pub modes: Vec<FloquetMode>,
    /// Largest \|μ\| (apart from the trivial multiplier of an autonomous orbit).
    pub max_multiplier: f64,
    /// Largest real part of the exponents (apart from that mode's), 1/s.
    pub max_re: f64,
    /// Stable, marginal or unstable.
    pub verdict: Verdict,
    /// Which frame the resolved frequencies refer to.
    pub frame: String,
}

/// Floquet analysis of `sys` along the trajectory from (t0, x0) over one period (the caller
/// makes sure that trajectory is periodic, e.g. a rotor in steady rotation).
pub fn floquet<S: Linearizable + ?Sized>(
    sys: &mut S,
    t0: f64,
    x0: &[f64],
    opts: &FloquetOptions,
) -> Result<FloquetResult, AnalysisError> {
    check_state(sys, x0)?;
    check_options(opts)?;
    let ns = sys.state_len();
    let n = sys.tangent_len();
    let m = opts.samples;
    let per_sample = opts.steps / m;
    let h_t = opts.period / opts.steps as f64;
    let mut rk = Rk4::new(ns);
    // Nominal trajectory at the sample times 0..=M.
    let mut nominal = vec![x0.to_vec()];
    let mut x = x0.to_vec();
    for s in 0..m {
        for k in 0..per_sample {
            rk.step(sys, t0 + (s * per_sample + k) as f64 * h_t, &mut x, h_t)?;
        }
        nominal.push(x.clone());
    }
    // phi[s] = Φ(t_s), s = 0..=M.
    let mut phi: Vec<DMatrix<f64>> = (0..=m).map(|_| DMatrix::zeros(n, n)).collect();
    let mut dx = vec![0.0; n];
    let mut xp = vec![0.0; ns];
    let mut dp = vec![0.0; n];
    for j in 0..n {
        let hj = opts.rel_step * sys.tangent_scale(x0, j).max(1.0);
        for sign in [1.0, -1.0] {
            dx.fill(0.0);
            dx[j] = sign * hj;
            sys.retract(x0, &dx, &mut xp);
            for s in 0..m {
                for k in 0..per_sample {
                    rk.step(sys, t0 + (s * per_sample + k) as f64 * h_t, &mut xp, h_t)?;
                }
                sys.local_difference(&nominal[s + 1], &xp, &mut dp);
                for r in 0..n {
                    phi[s + 1][(r, j)] += sign * dp[r] / (2.0 * hj);
                }
            }
        }
        phi[0][(j, j)] = 1.0;
    }
    analyze(sys, t0, phi, nominal, opts)
}

/// Floquet analysis along a given periodic trajectory `nominal(t, x)` (written into x, length
/// `state_len`) by the fourth-order Magnus integrator of the variational equation: over each of
/// `opts.steps` steps Φ ← exp(h/2 (A₁ + A₂) + (√3 h²/12)[A₂, A₁]) Φ, with A₁, A₂ the tangent
/// Jacobians (central differences) at the Gauss points t + (1/2 ∓ √3/6) h. Unconditionally
/// stable, so stiff systems (a stiff rotor-speed loop) need no tiny steps; global error O(h⁴).
pub fn floquet_magnus<S: Linearizable + ?Sized>(
    sys: &mut S,
    t0: f64,
    mut nominal: impl FnMut(f64, &mut [f64]),
    opts: &FloquetOptions,
) -> Result<FloquetResult, AnalysisError> {
    check_options(opts)?;
    let ns = sys.state_len();
    let n = sys.tangent_len();
    let m = opts.samples;
    let per_sample = opts.steps / m;
    let h = opts.period / opts.steps as f64;
    let mut x = vec![0.0; ns];
    let mut samples = Vec::with_capacity(m + 1);
    for s in 0..=m {
        nominal(t0 + s as f64 * opts.period / m as f64, &mut x);
        check_state(sys, &x)?;
        samples.push(x.clone());
    }
    let mut phi: Vec<DMatrix<f64>> = Vec::with_capacity(m + 1);
    let mut cur = DMatrix::<f64>::identity(n, n);
    phi.push(cur.clone());
    let mut a1 = DMatrix::zeros(n, n);
    let mut a2 = DMatrix::zeros(n, n);
    let g = 3f64.sqrt() / 6.0;
    for s in 0..m {
        for k in 0..per_sample {
            let t = t0 + (s * per_sample + k) as f64 * h;
            for (tg, a) in [(t + (0.5 - g) * h, &mut a1), (t + (0.5 + g) * h, &mut a2)] {
                nominal(tg, &mut x);
                let xs = x.clone();
                state_jacobian(
                    sys,
                    tg,
                    &xs,
                    opts.rel_step,
                    |sy, j| sy.tangent_scale(&xs, j),
                    a,
                )?;
            }
            let comm = &a2 * &a1 - &a1 * &a2;
            let omega_m = (&a1 + &a2) * (0.5 * h) + comm * (3f64.sqrt() * h * h / 12.0);
            cur = omega_m.exp() * cur;
        }
        phi.push(cur.clone());
    }
    analyze(sys, t0, phi, samples, opts)
}

fn check_options(opts: &FloquetOptions) -> Result<(), AnalysisError> {
    if !(opts.period.is_finite() && opts.period > 0.0) {
        return Err(AnalysisError::OutOfRange {
            name: "period".into(),
            value: opts.period,
            range: "(0, ∞) s".into(),
        });
    }
    if opts.samples < 4 || opts.steps < opts.samples || !opts.steps.is_multiple_of(opts.samples) {
        return Err(AnalysisError::OutOfRange {
            name: "steps".into(),
            value: opts.steps as f64,
            range: format!("a multiple of samples = {} (samples ≥ 4)", opts.samples),
        });
    }
    Ok(())
}

/// Multipliers, exponents, resolved frequencies and verdict from Φ(t_s) at the M + 1 sample
/// times and the nominal states there.
fn analyze<S: Linearizable + ?Sized>(
    sys: &mut S,
    t0: f64,
    phi: Vec<DMatrix<f64>>,
    nominal: Vec<Vec<f64>>,
    opts: &FloquetOptions,
) -> Result<FloquetResult, AnalysisError> {
    let m = opts.samples;
    let n = sys.tangent_len();
    let big_omega = TAU / opts.period;
    let x0 = nominal[0].clone();
    let monodromy = phi[m].clone();
    super::eigen::check_finite("monodromy", &monodromy)?;
    let eig = eigen_decomposition(&monodromy)?;
    let orbit = orbit_mode(sys, t0, &x0, &monodromy, &eig);
    let dofs = sys.dofs();
    let mbc = opts
        .mbc_rotor
        .and_then(|r| MbcTransform::new(&dofs, n, r).ok());
    let azimuths: Option<Vec<(f64, f64)>> = match (&mbc, opts.mbc_rotor) {
        (Some(_), Some(r)) => nominal[..m]
            .iter()
            .map(|xs| Some((sys.rotor_azimuth(xs, r)?, sys.rotor_speed(xs, r)?)))
            .collect(),
        _ => None,
    };
    let (frame, fixed_dofs) = match (&mbc, &azimuths) {
        (Some(t), Some(_)) => (
            "fixed (multi-blade coordinates)".to_string(),
            t.mbc_dofs(&dofs),
        ),
        _ => ("as modeled (state coordinates)".to_string(), dofs.clone()),
    };
    let tol = 1e-6_f64.max(1e3 * opts.rel_step);
    let rotor_omega = opts
        .mbc_rotor
        .and_then(|r| sys.rotor_speed(&x0, r))
        .unwrap_or(big_omega);
    let several_rotors = dofs.iter().filter(|d| d.role == DofRole::Drive).count() >= 2;
    let mut modes = Vec::with_capacity(n);
    let mut w = vec![C64::new(0.0, 0.0); n];
    let mut p_s: Vec<Vec<C64>> = vec![vec![C64::new(0.0, 0.0); n]; m];
    for k in 0..n {
        let mu = eig.values[k];
        let (re, mut principal) = if mu.norm() > 0.0 {
            (mu.norm().ln() / opts.period, mu.arg() / opts.period)
        } else {
            (f64::NEG_INFINITY, 0.0)
        };
        if principal <= -PI / opts.period {
            principal += big_omega;
        }
        for (i, c) in eig.vectors.column(k).iter().enumerate() {
            w[i] = *c;
        }
        // Clamped so that e^{−η t} stays finite over one period for multipliers at or near zero.
        let eta0 = C64::new(
            if re.is_finite() {
                re.max(-600.0 / opts.period)
            } else {
                -600.0 / opts.period
            },
            principal,
        );
        // Periodic part at the samples, in the analysis frame.
        for s in 0..m {
            let ts = s as f64 * opts.period / m as f64;
            let decay = (-eta0 * ts).exp();
            for r in 0..n {
                let mut acc = C64::new(0.0, 0.0);
                for c in 0..n {
                    acc += w[c] * phi[s][(r, c)];
                }
                p_s[s][r] = acc * decay;
            }
            if let (Some(t), Some(az)) = (&mbc, &azimuths) {
                p_s[s] = t.to_mbc(&p_s[s], az[s].0, az[s].1);
            }
        }
        let (harmonic, share, vec_h) = dominant_harmonic(&p_s, big_omega, &fixed_dofs);
        let im = principal + harmonic as f64 * big_omega;
        let lambda = C64::new(eta0.re, im);
        let mut mode = Mode::from_eigenvalue(
            C64::new(re.max(-1e300), im),
            big_omega,
            "state".to_string(),
            Vec::new(),
        );
        mode.re = re;
        if !fixed_dofs.is_empty() {
            let names = mode_names(&vec_h, lambda, &fixed_dofs, rotor_omega);
            mode.label = names.label;
            mode.family = names.family;
            mode.participation = names.participation;
            mode.role = names.role;
            mode.blade_share = names.blade_share;
        }
        let along_orbit = orbit == Some(k);
        let rotor_phase = !along_orbit
            && several_rotors
            && mode.role == DofRole::Drive
            && (mu - C64::new(1.0, 0.0)).norm() < 1e-3;
        if along_orbit {
            mode.label =
                "phase along the orbit (the rotor's azimuth): neutral by construction".to_string();
        } else if rotor_phase {
            mode.label = "the rotors' azimuths (a shift along the orbit, or of one rotor against the other): neutral by construction".to_string();
        }
        modes.push(FloquetMode {
            along_orbit,
            rotor_phase,
            mode,
            multiplier_re: mu.re,
            multiplier_im: mu.im,
            multiplier_abs: mu.norm(),
            principal_im: principal,
            harmonic,
            harmonic_share: share,
            ambiguous: share < opts.ambiguity_share,
        });
    }
    modes.sort_by(|a, b| {
        a.mode
            .freq_rad_s
            .total_cmp(&b.mode.freq_rad_s)
            .then(a.mode.re.total_cmp(&b.mode.re))
    });
    // The trivial multiplier of an autonomous orbit, and the free phase between rotors, say
    // nothing about stability.
    let judged = || modes.iter().filter(|m| !m.along_orbit && !m.rotor_phase);
    let max_multiplier = judged().map(|m| m.multiplier_abs).fold(0.0, f64::max);
    let max_re = judged()
        .map(|m| m.mode.re)
        .fold(f64::NEG_INFINITY, f64::max);
    let verdict = if max_multiplier > 1.0 + tol {
        Verdict::Unstable
    } else if max_multiplier >= 1.0 - tol {
        Verdict::Marginal
    } else {
        Verdict::Stable
    };
    let revolutions = opts
        .mbc_rotor
        .and_then(|r| sys.rotor_speed(&x0, r))
        .map_or(0, |w| (opts.period * w.abs() / TAU).round() as usize);
    Ok(FloquetResult {
        period: opts.period,
        omega: big_omega,
        revolutions,
        monodromy,
        modes,
        max_multiplier,
        max_re,
        verdict,
        frame,
    })
}

/// The trivial Floquet mode of an autonomous system's periodic orbit: Φ(T) maps the orbit's
/// tangent ẋ(t0) to itself, so multiplier 1 with eigenvector ẋ(t0) (a shift of phase along the
/// orbit: for a rotor turning under its own drive, of its azimuth). Returns the index of the
/// eigenpair with multiplier within 1e-3 of 1 whose eigenvector is parallel to ẋ(t0) (cosine
/// above 0.99), when Φ(T) ẋ(t0) = ẋ(t0) to 1e-3 (not so for an orbit forced by time, or at an
/// equilibrium, where ẋ = 0).
fn orbit_mode<S: Linearizable + ?Sized>(
    sys: &mut S,
    t0: f64,
    x0: &[f64],
    monodromy: &DMatrix<f64>,
    eig: &super::eigen::EigenDecomposition,
) -> Option<usize> {
    let n = monodromy.nrows();
    let mut f = vec![0.0; n];
    sys.tangent_derivative(t0, x0, &mut f).ok()?;
    let f = nalgebra::DVector::from_vec(f);
    let norm = f.norm();
    if !(norm.is_finite() && norm > 0.0) {
        return None;
    }
    if (monodromy * &f - &f).norm() > 1e-3 * norm {
        return None;
    }
    (0..eig.values.len())
        .filter(|&k| (eig.values[k] - C64::new(1.0, 0.0)).norm() < 1e-3)
        .map(|k| {
            let v = eig.vectors.column(k);
            let dot: C64 = v.iter().zip(f.iter()).map(|(a, b)| *a * *b).sum();
            let vn = v.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt();
            (k, dot.norm() / (vn * norm))
        })
        .filter(|(_, cos)| *cos > 0.99)
        .max_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(k, _)| k)
}

/// The harmonic h (|h| < M/2) with the largest energy in the sampled periodic part, its energy
/// share, and its coefficient vector P_h.
fn dominant_harmonic(p: &[Vec<C64>], omega: f64, dofs: &[DofInfo]) -> (i64, f64, Vec<C64>) {
    let m = p.len();
    let n = p.first().map_or(0, Vec::len);
    let hmax = (m / 2 - 1) as i64;
    let mut best = (0_i64, -1.0, vec![C64::new(0.0, 0.0); n]);
    let mut total = 0.0;
    let mut coef = vec![C64::new(0.0, 0.0); n];
    for h in -hmax..=hmax {
        coef.fill(C64::new(0.0, 0.0));
        for (s, ps) in p.iter().enumerate() {
            let e = C64::from_polar(1.0 / m as f64, -TAU * (h * s as i64) as f64 / m as f64);
            for r in 0..n {
                coef[r] += ps[r] * e;
            }
        }
        // Frequency-independent weights (Ω² on displacements), so that no harmonic is favored
        // by its own frequency: Σ_j w_j (Ω² |P_pos|² + |P_rate|²).
        let energy = if dofs.is_empty() {
            coef.iter().map(|c| c.norm_sqr()).sum()
        } else {
            raw_energy(&coef, C64::new(0.0, omega), dofs)
        };
        total += energy;
        if energy > best.1 {
            best = (h, energy, coef.clone());
        }
    }
    let share = if total > 0.0 { best.1 / total } else { 0.0 };
    (best.0, share, best.2)
}

/// Unnormalized energy Σ_j w_j (\|λ\|² \|φ_j\|² + \|φ̇_j\|²) at reference rate λ, with the weights of [`participation`](super::participation).
fn raw_energy(v: &[C64], lambda: C64, dofs: &[DofInfo]) -> f64 {
    let l2 = lambda.norm_sqr();
    dofs.iter()
        .map(|d| {
            let p = v[d.position].norm_sqr();
            match d.rate {
                Some(r) => d.inertia * (l2 * p + v[r].norm_sqr()),
                None => d.inertia * p,
            }
        })
        .sum()
}
