//! Multi-blade (Coleman) coordinates for rotors with N ≥ 3 blades.
//!
//! | symbol | meaning | unit |
//! |---|---|---|
//! | N | blades on the rotor | – |
//! | ψ_k = ψ + 2πk/N | azimuth of blade k (ψ that of blade 0) | rad |
//! | q_k | hinge angle of blade k (rotating frame) | rad |
//! | q₀, q_nc, q_ns, q_d | collective, cyclic n cos/sin, differential (even N) | rad |
//! | T(ψ) | q_k = q₀ + Σ_n (q_nc cos nψ_k + q_ns sin nψ_k) + q_d (−1)^k | – |
//! | L(ψ) | tangent map x = L z: positions T, rates T ż_pos + Ω T′ z_pos | – |
//! | A_M | L⁻¹ (A L − L̇), L̇ = Ω dL/dψ (Ω constant) | 1/s |
//!
//! Components that are not blade hinges pass through unchanged. For an isotropic rotor in
//! steady hover, A_M is constant although A(ψ) in blade coordinates is periodic.

use super::{AnalysisError, C64, DofInfo, MbcDof, MbcKind};
use nalgebra::DMatrix;
use std::f64::consts::TAU;

/// The Coleman transform of one rotor's blade DOFs.
#[derive(Clone, Debug)]
pub struct MbcTransform {
    /// Tangent dimension n.
    n: usize,
    /// Blade count N.
    n_blades: usize,
    /// Rotor index.
    rotor: usize,
    /// Per hinge motion: (motion, position indices by blade, rate indices by blade).
    groups: Vec<(String, Vec<usize>, Vec<usize>)>,
    /// Coordinate kind of MBC row r (0..N).
    kinds: Vec<MbcKind>,
}

impl MbcTransform {
    /// Builds the transform for rotor `rotor` from the model's DOFs. Every blade DOF of that
    /// rotor must have a rate index, and each motion must be present on all N ≥ 3 blades.
    pub fn new(dofs: &[DofInfo], n_tangent: usize, rotor: usize) -> Result<Self, AnalysisError> {
        let blade: Vec<&DofInfo> = dofs
            .iter()
            .filter(|d| d.blade.as_ref().is_some_and(|b| b.rotor == rotor))
            .collect();
        let Some(first) = blade.first().and_then(|d| d.blade.as_ref()) else {
            return Err(AnalysisError::Unsupported(format!(
                "multi-blade coordinates: rotor {rotor} has no blade DOFs"
            )));
        };
        let nb = first.n_blades;
        if nb < 3 {
            return Err(AnalysisError::OutOfRange {
                name: "n_blades (multi-blade coordinates)".into(),
                value: nb as f64,
                range: "3 or more".into(),
            });
        }
        let mut groups: Vec<(String, Vec<usize>, Vec<usize>)> = Vec::new();
        for d in &blade {
            let b = d.blade.as_ref().expect("filtered on blade DOFs above");
            let rate = d.rate.ok_or_else(|| {
                AnalysisError::Unsupported(format!(
                    "multi-blade coordinates: {} has no rate state",
                    d.label
                ))
            })?;
            let g = match groups.iter().position(|g| g.0 == b.motion) {
                Some(g) => g,
                None => {
                    groups.push((b.motion.clone(), vec![usize::MAX; nb], vec![usize::MAX; nb]));
                    groups.len() - 1
                }
            };
            if b.blade >= nb || b.n_blades != nb {
                return Err(AnalysisError::Unsupported(format!(
                    "multi-blade coordinates: {} has an inconsistent blade index",
                    d.label
                )));
            }
            groups[g].1[b.blade] = d.position;
            groups[g].2[b.blade] = rate;
        }
        for g in &groups {
            if g.1.contains(&usize::MAX) {
                return Err(AnalysisError::Unsupported(format!(
                    "multi-blade coordinates: the {} hinge is not present on every blade",
                    g.0
                )));
            }
        }
        let mut kinds = vec![MbcKind::Collective];
        for h in 1..=(nb - 1) / 2 {
            kinds.push(MbcKind::Cos(h));
            kinds.push(MbcKind::Sin(h));
        }
        if nb.is_multiple_of(2) {
            kinds.push(MbcKind::Differential);
        }
        Ok(Self {
            n: n_tangent,
            n_blades: nb,
            rotor,
            groups,
            kinds,
        })
    }

    /// Blade count N.
    pub fn n_blades(&self) -> usize {
        self.n_blades
    }

    /// T(ψ) (and its first and second ψ-derivatives), N×N: blade k row, MBC column.
    fn blade_matrix(&self, psi: f64, order: u8) -> DMatrix<f64> {
        let nb = self.n_blades;
        DMatrix::from_fn(nb, nb, |k, c| {
            let pk = psi + TAU * k as f64 / nb as f64;
            match (self.kinds[c], order) {
                (MbcKind::Collective, 0) => 1.0,
                (MbcKind::Collective, _) => 0.0,
                (MbcKind::Differential, 0) => {
                    if k.is_multiple_of(2) {
                        1.0
                    } else {
                        -1.0
                    }
                }
                (MbcKind::Differential, _) => 0.0,
                (MbcKind::Cos(h), o) => {
                    let hf = h as f64;
                    match o {
                        0 => (hf * pk).cos(),
                        1 => -hf * (hf * pk).sin(),
                        _ => -hf * hf * (hf * pk).cos(),
                    }
                }
                (MbcKind::Sin(h), o) => {
                    let hf = h as f64;
                    match o {
                        0 => (hf * pk).sin(),
                        1 => hf * (hf * pk).cos(),
                        _ => -hf * hf * (hf * pk).sin(),
                    }
                }
            }
        })
    }

    /// L(ψ) and L̇ = Ω dL/dψ for rotor speed Ω (rad/s), both n×n.
    pub fn tangent_maps(&self, psi: f64, omega: f64) -> (DMatrix<f64>, DMatrix<f64>) {
        let t0 = self.blade_matrix(psi, 0);
        let t1 = self.blade_matrix(psi, 1);
        let t2 = self.blade_matrix(psi, 2);
        let mut l = DMatrix::identity(self.n, self.n);
        let mut ld = DMatrix::zeros(self.n, self.n);
        for (_, pos, rate) in &self.groups {
            for k in 0..self.n_blades {
                for c in 0..self.n_blades {
                    l[(pos[k], pos[c])] = t0[(k, c)];
                    l[(rate[k], rate[c])] = t0[(k, c)];
                    l[(rate[k], pos[c])] = omega * t1[(k, c)];
                    ld[(pos[k], pos[c])] = omega * t1[(k, c)];
                    ld[(rate[k], rate[c])] = omega * t1[(k, c)];
                    ld[(rate[k], pos[c])] = omega * omega * t2[(k, c)];
                }
            }
        }
        (l, ld)
    }

    /// The state matrix in multi-blade coordinates, A_M = L⁻¹ (A L − L̇), at blade-0 azimuth
    /// ψ (rad) and constant rotor speed Ω (rad/s).
    pub fn transform_state_matrix(
        &self,
        a: &DMatrix<f64>,
        psi: f64,
        omega: f64,
    ) -> Result<DMatrix<f64>, AnalysisError> {
        if a.nrows() != self.n || a.ncols() != self.n {
            return Err(AnalysisError::DimensionMismatch {
                what: "state matrix for MBC".into(),
                expected: self.n,
                got: a.nrows(),
            });
        }
        // L, L̇ and L⁻¹ differ from 1 and 0 only in each hinge group's blade rows and columns,
        // so the products touch those alone (two dense n×n products cost 3 % of a locus).
        let nb = self.n_blades;
        let t0 = self.blade_matrix(psi, 0);
        let t1 = self.blade_matrix(psi, 1) * omega;
        let t2 = self.blade_matrix(psi, 2) * (omega * omega);
        let w = self.inverse_blade_matrix(psi);
        let coupling = rate_coupling(&w, &t1);
        // M = A L − L̇, column by column of each group: L's position column c is
        // T e_c on the positions and Ω T′ e_c on the rates, its rate column T e_c on the rates.
        let mut m = a.clone();
        for (_, pos, rate) in &self.groups {
            for c in 0..nb {
                for r in 0..self.n {
                    let (mut at_pos, mut at_rate) = (0.0, 0.0);
                    for k in 0..nb {
                        at_pos += a[(r, pos[k])] * t0[(k, c)] + a[(r, rate[k])] * t1[(k, c)];
                        at_rate += a[(r, rate[k])] * t0[(k, c)];
                    }
                    m[(r, pos[c])] = at_pos;
                    m[(r, rate[c])] = at_rate;
                }
            }
            for k in 0..nb {
                for c in 0..nb {
                    m[(pos[k], pos[c])] -= t1[(k, c)];
                    m[(rate[k], rate[c])] -= t1[(k, c)];
                    m[(rate[k], pos[c])] -= t2[(k, c)];
                }
            }
        }
        // A_M = L⁻¹ M, row by row of each group: z_pos = W x_pos, z_rate = W x_rate + C x_pos
        // with C = −Ω W T′ W.
        let mut am = m.clone();
        for (_, pos, rate) in &self.groups {
            for col in 0..self.n {
                for c in 0..nb {
                    let (mut z_pos, mut z_rate) = (0.0, 0.0);
                    for k in 0..nb {
                        z_pos += w[(c, k)] * m[(pos[k], col)];
                        z_rate +=
                            w[(c, k)] * m[(rate[k], col)] + coupling[(c, k)] * m[(pos[k], col)];
                    }
                    am[(pos[c], col)] = z_pos;
                    am[(rate[c], col)] = z_rate;
                }
            }
        }
        Ok(am)
    }

    /// L⁻¹ at azimuth ψ (rad) and rotor speed Ω (rad/s), in closed form, as a dense n×n matrix:
    /// with W = T⁻¹ ([`Self::inverse_blade_matrix`]), z_pos = W x_pos and
    /// z_rate = W (x_rate − Ω T′ z_pos), as [`Self::to_mbc`] maps a vector.
    /// [`Self::transform_state_matrix`] applies the same blocks group by group.
    pub fn inverse_tangent_map(&self, psi: f64, omega: f64) -> DMatrix<f64> {
        let nb = self.n_blades;
        let w = self.inverse_blade_matrix(psi);
        let coupling = rate_coupling(&w, &(self.blade_matrix(psi, 1) * omega));
        let mut li = DMatrix::identity(self.n, self.n);
        for (_, pos, rate) in &self.groups {
            for c in 0..nb {
                for k in 0..nb {
                    li[(pos[c], pos[k])] = w[(c, k)];
                    li[(rate[c], rate[k])] = w[(c, k)];
                    li[(rate[c], pos[k])] = coupling[(c, k)];
                }
            }
        }
        li
    }

    /// Maps a (complex) tangent vector x in blade coordinates to z = L⁻¹ x in multi-blade
    /// coordinates at azimuth ψ and rotor speed Ω.
    pub fn to_mbc(&self, x: &[C64], psi: f64, omega: f64) -> Vec<C64> {
        let nb = self.n_blades;
        let w = self.inverse_blade_matrix(psi);
        let t1 = self.blade_matrix(psi, 1);
        let mut z = x.to_vec();
        for (_, pos, rate) in &self.groups {
            // Positions z = W q, then rates ż = W (q̇ − Ω T′ z).
            let zp: Vec<C64> = (0..nb)
                .map(|c| (0..nb).map(|k| x[pos[k]] * w[(c, k)]).sum())
                .collect();
            let corr: Vec<C64> = (0..nb)
                .map(|k| x[rate[k]] - (0..nb).map(|c| zp[c] * (omega * t1[(k, c)])).sum::<C64>())
                .collect();
            for c in 0..nb {
                z[pos[c]] = zp[c];
                z[rate[c]] = (0..nb).map(|k| corr[k] * w[(c, k)]).sum();
            }
        }
        z
    }

    /// W = T(ψ)⁻¹, N×N (MBC row, blade column): (1/N) [1; 2 cos nψ_k; 2 sin nψ_k; (−1)^k].
    fn inverse_blade_matrix(&self, psi: f64) -> DMatrix<f64> {
        let nb = self.n_blades;
        DMatrix::from_fn(nb, nb, |c, k| {
            self.inverse_weight(self.kinds[c], psi, k) / nb as f64
        })
    }

    fn inverse_weight(&self, kind: MbcKind, psi: f64, k: usize) -> f64 {
        let pk = psi + TAU * k as f64 / self.n_blades as f64;
        match kind {
            MbcKind::Collective => 1.0,
            MbcKind::Differential => {
                if k.is_multiple_of(2) {
                    1.0
                } else {
                    -1.0
                }
            }
            MbcKind::Cos(h) => 2.0 * (h as f64 * pk).cos(),
            MbcKind::Sin(h) => 2.0 * (h as f64 * pk).sin(),
        }
    }

    /// The DOF list in multi-blade coordinates: blade DOFs of this rotor replaced (same
    /// indices) by collective / cyclic / differential DOFs, labeled e.g. "lag 1c".
    pub fn mbc_dofs(&self, dofs: &[DofInfo]) -> Vec<DofInfo> {
        let mut out: Vec<DofInfo> = dofs.to_vec();
        for (motion, pos, _) in &self.groups {
            for (c, kind) in self.kinds.iter().enumerate() {
                let Some(d) = out.iter_mut().find(|d| d.position == pos[c]) else {
                    continue;
                };
                let suffix = match kind {
                    MbcKind::Collective => "0".to_string(),
                    MbcKind::Cos(h) => format!("{h}c"),
                    MbcKind::Sin(h) => format!("{h}s"),
                    MbcKind::Differential => "d".to_string(),
                };
                let rotor = if self.rotor == 0 {
                    String::new()
                } else {
                    format!("rotor {} ", self.rotor)
                };
                d.label = format!("{rotor}{motion} {suffix}");
                d.blade = None;
                d.mbc = Some(MbcDof {
                    rotor: self.rotor,
                    motion: motion.clone(),
                    kind: *kind,
                });
            }
        }
        out
    }
}

/// Fixed-frame label of a mode whose leading DOF is a multi-blade coordinate: collective
/// (coning for flap), differential, or a cyclic pair. For the pair, the whirl of (q_nc, q_ns)
/// is forward (with the rotor) when \|c + i s\|² > \|c − i s\|² for the complex amplitudes at
/// ω > 0; with ω_f the signed whirl frequency (positive forward), the mode is progressive when
/// ω_f > nΩ (in the rotating frame the blade pattern travels forward) and regressive otherwise
/// L⁻¹'s block from blade positions to multi-blade rates, −W (Ω T′) W, for W = T⁻¹ and
/// `omega_t1` = Ω T′ (N×N).
fn rate_coupling(w: &DMatrix<f64>, omega_t1: &DMatrix<f64>) -> DMatrix<f64> {
    -(w * omega_t1 * w)
}

/// (the regressive lag mode of a soft in-plane rotor whirls forward at Ω(1 − ν)).
pub fn mbc_label(
    v: &[C64],
    lambda: C64,
    dofs: &[DofInfo],
    omega: f64,
    lead: usize,
) -> Option<String> {
    let m = dofs[lead].mbc.as_ref()?;
    let rotor = if m.rotor == 0 {
        String::new()
    } else {
        format!("rotor {} ", m.rotor)
    };
    match m.kind {
        MbcKind::Collective => Some(if m.motion == "flap" {
            format!("{rotor}coning (collective flap)")
        } else {
            format!("{rotor}collective {}", m.motion)
        }),
        MbcKind::Differential => Some(format!("{rotor}differential {}", m.motion)),
        MbcKind::Cos(h) | MbcKind::Sin(h) => {
            let wf = cyclic_whirl(v, lambda, dofs, lead, h)?;
            let dir = if wf > h as f64 * omega.abs() {
                "progressive"
            } else {
                "regressive"
            };
            Some(if h == 1 {
                format!("{rotor}{dir} {}", m.motion)
            } else {
                format!("{rotor}{dir} {} (cyclic {h})", m.motion)
            })
        }
    }
}

/// The signed whirl frequency ω_f (positive forward, with the rotor), rad/s, of a mode whose
/// leading DOF `lead` is one of the harmonic-`h` cyclic pair (q_hc, q_hs): forward when
/// \|c + i s\|² ≥ \|c − i s\|² for the complex amplitudes at ω > 0.
fn cyclic_whirl(v: &[C64], lambda: C64, dofs: &[DofInfo], lead: usize, h: usize) -> Option<f64> {
    let m = dofs[lead].mbc.as_ref()?;
    let find = |want: MbcKind| {
        dofs.iter().position(|d| {
            d.mbc
                .as_ref()
                .is_some_and(|x| x.rotor == m.rotor && x.motion == m.motion && x.kind == want)
        })
    };
    let (ic, is) = (find(MbcKind::Cos(h))?, find(MbcKind::Sin(h))?);
    let (mut c, mut s) = (v[dofs[ic].position], v[dofs[is].position]);
    if lambda.im < 0.0 {
        c = c.conj();
        s = s.conj();
    }
    let i = C64::new(0.0, 1.0);
    let forward = (c + i * s).norm_sqr() >= (c - i * s).norm_sqr();
    Some(if forward {
        lambda.im.abs()
    } else {
        -lambda.im.abs()
    })
}

/// The eigenvalue λ = σ ± iω_F of a multi-blade mode as seen on the blades: the same σ, and
/// for a mode led by a harmonic-h cyclic coordinate the rotating-frame frequency |ω_f − hΩ|
/// (ω_f the signed whirl frequency); collective, differential and non-rotor modes unchanged. A
/// coupled mode is read from its leading blade DOF when the blades hold enough of its energy
/// (see [`super::modes::reading_dof`]), as its label is.
pub fn rotating_frame_eigenvalue(v: &[C64], lambda: C64, dofs: &[DofInfo], omega: f64) -> C64 {
    let share = super::participation(v, lambda, dofs);
    let mut order: Vec<usize> = (0..dofs.len()).collect();
    // By decreasing share, equal shares by index (the order a stable sort gives), without the
    // stable sort's scratch allocation.
    order.sort_unstable_by(|&a, &b| share[b].total_cmp(&share[a]).then(a.cmp(&b)));
    let Some(lead) = super::modes::reading_dof(&order, &share, dofs) else {
        return lambda;
    };
    let Some(MbcKind::Cos(h) | MbcKind::Sin(h)) = dofs[lead].mbc.as_ref().map(|m| m.kind) else {
        return lambda;
    };
    match cyclic_whirl(v, lambda, dofs, lead, h) {
        Some(wf) => {
            let w = (wf - h as f64 * omega.abs()).abs();
            C64::new(lambda.re, if lambda.im < 0.0 { -w } else { w })
        }
        None => lambda,
    }
}
