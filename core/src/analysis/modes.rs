//! Modes of a linear model: eigenvalue, frequency (rad/s, Hz, per rev), damping ratio, and a
//! label from the eigenvector's energy participation.
//!
//! | symbol | meaning | unit |
//! |---|---|---|
//! | λ = σ + iω | eigenvalue | 1/s, rad/s |
//! | ω_n = \|λ\| | undamped natural frequency | rad/s |
//! | ζ = −σ/\|λ\| | damping ratio (0 for λ = 0) | – |
//! | Ω | rotor speed used for per-rev | rad/s |
//! | e_j = w_j (\|λ φ_j\|² + \|φ̇_j\|²) | energy share of DOF j (w_j its inertia) | J-like |
//!
//! Blade DOFs that move together on all blades are labeled by their blade-phase pattern
//! φ_k ∝ e^{i 2π n k / N} (k the blade index, ω > 0): n = 0 collective (coning for flap),
//! n = N/2 differential, n = 1 regressive cyclic (fixed-frame frequency |ω − Ω|), n = N − 1
//! progressive cyclic (ω + Ω), other n the higher cyclic pairs.

use super::{AnalysisError, C64, DofInfo, DofRole, EigenDecomposition, eigen_decomposition};
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;

/// Slowest rotor speed that per-rev frequencies are given for, rad/s (10⁻⁵ rpm): below it the
/// rotor stands still for the purpose, and a Newton equilibrium of a rotor at rest, whose Ω is
/// zero only to rounding (about 10⁻²² rad/s), does not give per-rev values of 10²².
pub const MIN_OMEGA_FOR_PER_REV: f64 = 1e-6;

/// One mode of a linear model. Serialized as the stable JSON shape scripts use.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Mode {
    /// Real part σ of the eigenvalue, 1/s (negative is stable).
    pub re: f64,
    /// Imaginary part ω of the eigenvalue, rad/s.
    pub im: f64,
    /// Damped frequency \|ω\|, rad/s.
    pub freq_rad_s: f64,
    /// Damped frequency \|ω\|/2π, Hz.
    pub freq_hz: f64,
    /// Undamped natural frequency \|λ\|, rad/s.
    pub natural_freq_rad_s: f64,
    /// \|ω\|/Ω, per rev; `None` when no rotor speed applies (Ω = 0).
    pub per_rev: Option<f64>,
    /// Damping ratio ζ = −σ/\|λ\| (0 for λ = 0).
    pub damping_ratio: f64,
    /// Label from the largest energy participation, e.g. "blade 1 lag", "regressive lag",
    /// "progressive lag + airframe".
    pub label: String,
    /// The label without the partner a rotor mode moves ("progressive lag"): plots group a
    /// sweep's roots by it (see [`ModeNames::family`]).
    #[serde(default)]
    pub family: String,
    /// The largest energy shares (DOF label, fraction 0..1), largest first, at most 4.
    pub participation: Vec<(String, f64)>,
    /// The role of the DOF with the largest energy share (airframe, blade, drive, controller).
    #[serde(default)]
    pub role: DofRole,
    /// Energy share of the blade DOFs, 0..1: a mode with at least [`ROTOR_MODE_SHARE`] is a
    /// rotor mode even when a fuselage, stand or shaft DOF leads it.
    #[serde(default)]
    pub blade_share: f64,
}

impl Mode {
    /// Builds a mode from its eigenvalue; `omega` is the rotor speed for per-rev, rad/s (no
    /// per-rev value below [`MIN_OMEGA_FOR_PER_REV`]).
    pub fn from_eigenvalue(
        lambda: C64,
        omega: f64,
        label: String,
        participation: Vec<(String, f64)>,
    ) -> Self {
        let wn = lambda.norm();
        let w = lambda.im.abs();
        Mode {
            family: label.clone(),
            re: lambda.re,
            im: lambda.im,
            freq_rad_s: w,
            freq_hz: w / TAU,
            natural_freq_rad_s: wn,
            per_rev: if omega.abs() >= MIN_OMEGA_FOR_PER_REV && omega.is_finite() {
                Some(w / omega.abs())
            } else {
                None
            },
            damping_ratio: if wn > 0.0 { -lambda.re / wn } else { 0.0 },
            label,
            participation,
            role: DofRole::Airframe,
            blade_share: 0.0,
        }
    }

    /// Whether this is a rotor mode: its blade DOFs hold at least [`ROTOR_MODE_SHARE`] of its
    /// energy (the modes a "flap & lag only" view shows).
    pub fn is_rotor_mode(&self) -> bool {
        self.blade_share >= ROTOR_MODE_SHARE
    }

    /// The eigenvalue σ + iω.
    pub fn eigenvalue(&self) -> C64 {
        C64::new(self.re, self.im)
    }
}

/// Energy share of every DOF in eigenvector `v` of eigenvalue `lambda` (sums to 1).
pub fn participation(v: &[C64], lambda: C64, dofs: &[DofInfo]) -> Vec<f64> {
    let l2 = lambda.norm_sqr();
    let mut e: Vec<f64> = dofs
        .iter()
        .map(|d| {
            let p = v[d.position].norm_sqr();
            match d.rate {
                Some(r) => d.inertia * (l2 * p + v[r].norm_sqr()),
                None => d.inertia * p,
            }
        })
        .collect();
    let total: f64 = e.iter().sum();
    let disp: f64 = dofs
        .iter()
        .map(|d| d.inertia * v[d.position].norm_sqr())
        .sum();
    if total <= 1e-12 * disp {
        // λ ≈ 0: a pure displacement (rigid-body) mode; weigh displacements alone.
        e = dofs
            .iter()
            .map(|d| d.inertia * v[d.position].norm_sqr())
            .collect();
    }
    let total: f64 = e.iter().sum();
    if total > 0.0 {
        for x in &mut e {
            *x /= total;
        }
    }
    e
}

/// Smallest energy share of a mode's blade DOFs for the mode to count as a rotor mode (named by
/// its blade pattern and drawn on the page's "flap & lag only" plots) when a fuselage, stand or
/// shaft DOF leads it: a coupled mode such as the collective lag on a free shaft (led by the hub
/// rotation) or the regressive lag whirling the fuselage in roll.
pub const ROTOR_MODE_SHARE: f64 = 0.15;

/// Smallest energy share of the non-blade part of a rotor mode for its label to name that part,
/// as "progressive lag + airframe" (the lag whirl moving the hub) or "collective lag + shaft" (its
/// share is in [`Mode::blade_share`] and the participation list, not in the label, so that a
/// sweep's roots keep one name).
pub const PARTNER_SHARE: f64 = 0.05;

/// Total energy share of the blade DOFs (role [`DofRole::Blade`]) of `share`.
pub fn blade_share(share: &[f64], dofs: &[DofInfo]) -> f64 {
    dofs.iter()
        .zip(share)
        .filter(|(d, _)| d.role == DofRole::Blade)
        .map(|(_, s)| s)
        .sum()
}

/// The DOF a mode is read from: its leading DOF, or its leading blade DOF when that one is not
/// the lead but the blades hold at least [`ROTOR_MODE_SHARE`] of the energy. `order` lists DOF
/// indices by decreasing share.
pub fn reading_dof(order: &[usize], share: &[f64], dofs: &[DofInfo]) -> Option<usize> {
    let lead = *order.first()?;
    if dofs[lead].role == DofRole::Blade || blade_share(share, dofs) < ROTOR_MODE_SHARE {
        return Some(lead);
    }
    order
        .iter()
        .copied()
        .find(|&j| dofs[j].role == DofRole::Blade)
}

/// The name of a non-blade role in a rotor mode's label.
fn partner_name(role: DofRole) -> &'static str {
    match role {
        DofRole::Airframe => "airframe",
        DofRole::Drive => "shaft",
        DofRole::Controller => "controller",
        DofRole::Blade => "blades",
        DofRole::Inflow => "inflow",
    }
}

/// The non-blade role with the largest total share of a mode and that share, if it reaches
/// [`PARTNER_SHARE`].
fn partner(share: &[f64], dofs: &[DofInfo]) -> Option<(DofRole, f64)> {
    [
        DofRole::Airframe,
        DofRole::Drive,
        DofRole::Controller,
        DofRole::Inflow,
    ]
    .into_iter()
    .map(|r| {
        let s: f64 = dofs
            .iter()
            .zip(share)
            .filter(|(d, _)| d.role == r)
            .map(|(_, s)| s)
            .sum();
        (r, s)
    })
    .max_by(|a, b| a.1.total_cmp(&b.1))
    .filter(|(_, s)| *s >= PARTNER_SHARE)
}

/// Label of a mode from its eigenvector: the blade-phase pattern when blade DOFs of one motion
/// dominate and are shared by several blades, the fixed-frame multi-blade name when the DOFs are
/// multi-blade coordinates, else the dominant DOF (or the two leading ones). A rotor mode (see
/// [`reading_dof`]) whose fuselage, stand, shaft or controller share reaches [`PARTNER_SHARE`]
/// names it: "progressive lag + airframe". `omega` is the rotor speed, rad/s.
pub fn mode_names(v: &[C64], lambda: C64, dofs: &[DofInfo], omega: f64) -> ModeNames {
    let share = participation(v, lambda, dofs);
    let mut order: Vec<usize> = (0..dofs.len()).collect();
    // By decreasing share, equal shares by index (the order a stable sort gives), without the
    // stable sort's scratch allocation.
    order.sort_unstable_by(|&a, &b| share[b].total_cmp(&share[a]).then(a.cmp(&b)));
    let participation: Vec<(String, f64)> = order
        .iter()
        .take(4)
        .map(|&j| (dofs[j].label.clone(), share[j]))
        .collect();
    let role = order.first().map_or(DofRole::Airframe, |&j| dofs[j].role);
    let blades = blade_share(&share, dofs);
    let named = |label: String, family: String| ModeNames {
        label,
        family,
        participation: participation.clone(),
        role,
        blade_share: blades,
    };
    let Some(read) = reading_dof(&order, &share, dofs) else {
        return named("state".into(), "state".into());
    };
    if let Some(pattern) = blade_pattern(v, lambda, dofs, omega, read, &share) {
        let label = match partner(&share, dofs) {
            Some((role, _)) => format!("{pattern} + {}", partner_name(role)),
            None => pattern.clone(),
        };
        return named(label, pattern);
    }
    let lead = &dofs[order[0]];
    let mut label = lead.label.clone();
    if order.len() > 1 && share[order[0]] < 0.5 && share[order[1]] > 0.25 {
        label = format!("{} + {}", lead.label, dofs[order[1]].label);
    }
    named(label.clone(), label)
}

/// What [`mode_names`] finds for a mode.
#[derive(Clone, Debug, PartialEq)]
pub struct ModeNames {
    /// Its label, e.g. "progressive lag + airframe", "fuselage roll".
    pub label: String,
    /// Its label without the partner ("progressive lag"): the name plots group a sweep's roots
    /// under, so that a root keeps one series when its partner's share crosses [`PARTNER_SHARE`].
    pub family: String,
    /// The largest energy shares (DOF label, fraction 0..1), largest first, at most 4.
    pub participation: Vec<(String, f64)>,
    /// The role of the DOF with the largest energy share.
    pub role: DofRole,
    /// Energy share of the blade DOFs, 0..1.
    pub blade_share: f64,
}

/// The blade pattern a mode read from DOF `read` shows: its multi-blade name, or the
/// blade-phase pattern when several blades of one rotor and motion share the blades' energy;
/// `None` when `read` is no blade DOF or one blade moves alone.
fn blade_pattern(
    v: &[C64],
    lambda: C64,
    dofs: &[DofInfo],
    omega: f64,
    read: usize,
    share: &[f64],
) -> Option<String> {
    if let Some(l) = super::mbc::mbc_label(v, lambda, dofs, omega, read) {
        return Some(l);
    }
    let bd = dofs[read].blade.as_ref()?;
    let group: Vec<usize> = (0..dofs.len())
        .filter(|&j| {
            dofs[j]
                .blade
                .as_ref()
                .is_some_and(|b| b.rotor == bd.rotor && b.motion == bd.motion)
        })
        .collect();
    let gshare: f64 = group.iter().map(|&j| share[j]).sum();
    let n = bd.n_blades;
    if n < 2 || gshare <= 0.5 * blade_share(share, dofs) || share[read] >= 0.75 * gshare {
        return None;
    }
    // Several blades move: name the blade-phase pattern.
    let mut phi = vec![C64::new(0.0, 0.0); n];
    for &j in &group {
        if let Some(b) = &dofs[j].blade {
            phi[b.blade % n] = if lambda.im >= 0.0 {
                v[dofs[j].position]
            } else {
                v[dofs[j].position].conj()
            };
        }
    }
    let pattern = dominant_blade_pattern(&phi);
    let rotor = if bd.rotor == 0 {
        String::new()
    } else {
        format!("rotor {} ", bd.rotor)
    };
    Some(format!("{rotor}{}", pattern_name(pattern, n, &bd.motion)))
}

/// Index n of the largest blade-DFT component Σ_k φ_k e^{−i 2π n k/N}.
fn dominant_blade_pattern(phi: &[C64]) -> usize {
    let n = phi.len();
    let mut best = (0, -1.0);
    for p in 0..n {
        let mut acc = C64::new(0.0, 0.0);
        for (k, f) in phi.iter().enumerate() {
            acc += f * C64::from_polar(1.0, -TAU * (p * k) as f64 / n as f64);
        }
        if acc.norm_sqr() > best.1 {
            best = (p, acc.norm_sqr());
        }
    }
    best.0
}

/// Name of blade-phase pattern p of an N-bladed rotor for a hinge motion.
pub fn pattern_name(p: usize, n: usize, motion: &str) -> String {
    if p == 0 {
        return if motion == "flap" {
            "coning (collective flap)".into()
        } else {
            format!("collective {motion}")
        };
    }
    if 2 * p == n {
        return format!("differential {motion}");
    }
    let (dir, harm) = if 2 * p < n {
        ("regressive", p)
    } else {
        ("progressive", n - p)
    };
    if harm == 1 {
        format!("{dir} {motion}")
    } else {
        format!("{dir} {motion} (cyclic {harm})")
    }
}

/// The modes of state matrix `a`, labeled with `dofs`, per-rev by rotor speed `omega` (rad/s;
/// 0 for none). Sorted by frequency, then real part; complex pairs are listed once each
/// (both signs of ω), so the list has n entries.
pub fn modes_of(
    a: &DMatrix<f64>,
    dofs: &[DofInfo],
    omega: f64,
) -> Result<Vec<Mode>, AnalysisError> {
    let eig = eigen_decomposition(a)?;
    Ok(modes_from_eigen(&eig, dofs, omega))
}

/// Modes from a ready eigen-decomposition (see [`modes_of`]).
pub fn modes_from_eigen(eig: &EigenDecomposition, dofs: &[DofInfo], omega: f64) -> Vec<Mode> {
    modes_from_eigen_in(eig, dofs, omega, false)
}

/// As [`modes_from_eigen`]; with `rotating_view` the decomposition is of a multi-blade system
/// and each cyclic mode is given at its rotating-frame frequency
/// (see [`super::mbc::rotating_frame_eigenvalue`]).
pub fn modes_from_eigen_in(
    eig: &EigenDecomposition,
    dofs: &[DofInfo],
    omega: f64,
    rotating_view: bool,
) -> Vec<Mode> {
    let n = eig.values.len();
    let mut v = vec![C64::new(0.0, 0.0); n];
    let mut modes: Vec<Mode> = (0..n)
        .map(|k| {
            for (i, c) in eig.vectors.column(k).iter().enumerate() {
                v[i] = *c;
            }
            mode_from_eigenvector(&v, eig.values[k], dofs, omega, rotating_view)
        })
        .collect();
    modes.sort_by(|a, b| {
        a.freq_rad_s
            .total_cmp(&b.freq_rad_s)
            .then(a.re.total_cmp(&b.re))
            .then(b.im.total_cmp(&a.im))
    });
    modes
}

/// The mode of eigenvalue `lambda` with eigenvector `v`: labeled from `dofs` ("state" when
/// there are none), per-rev by `omega`; with `rotating_view`, a multi-blade mode is given at its
/// rotating-frame frequency (see [`super::mbc::rotating_frame_eigenvalue`]).
pub fn mode_from_eigenvector(
    v: &[C64],
    lambda: C64,
    dofs: &[DofInfo],
    omega: f64,
    rotating_view: bool,
) -> Mode {
    if dofs.is_empty() {
        return Mode::from_eigenvalue(lambda, omega, "state".to_owned(), Vec::new());
    }
    let names = mode_names(v, lambda, dofs, omega);
    let shown = if rotating_view {
        super::mbc::rotating_frame_eigenvalue(v, lambda, dofs, omega)
    } else {
        lambda
    };
    let mut mode = Mode::from_eigenvalue(shown, omega, names.label, names.participation);
    mode.family = names.family;
    mode.role = names.role;
    mode.blade_share = names.blade_share;
    mode
}

/// The least stable mode (largest real part) of a list, if any.
pub fn least_stable(modes: &[Mode]) -> Option<&Mode> {
    modes.iter().max_by(|a, b| a.re.total_cmp(&b.re))
}
