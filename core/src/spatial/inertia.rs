//! Rigid-body and articulated-body spatial inertias.

use super::transform::Transform;
use super::vectors::{ForceVec, MotionVec, skew};
use core::ops::{Add, AddAssign};
use nalgebra::{Matrix3, Matrix6, SymmetricEigen, Vector3};

/// The inertia of one rigid body, in that body's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidInertia {
    /// Mass m, kg (≥ 0; a massless link is allowed).
    pub mass: f64,
    /// Center of mass c in the body frame, m.
    pub com: Vector3<f64>,
    /// Rotational inertia about the center of mass, body axes, kg·m² (symmetric, positive semidefinite).
    pub inertia_com: Matrix3<f64>,
}

impl Default for RigidInertia {
    fn default() -> Self {
        RigidInertia::zero()
    }
}

impl RigidInertia {
    /// A body of mass `mass` (kg) with center of mass `com` (m, body frame) and rotational inertia
    /// `inertia_com` (kg·m², about the center of mass, body axes). Checked by [`RigidInertia::check`]
    /// when the body is added to a model.
    pub fn new(mass: f64, com: Vector3<f64>, inertia_com: Matrix3<f64>) -> Self {
        RigidInertia {
            mass,
            com,
            inertia_com,
        }
    }

    /// No mass and no inertia (a massless link).
    pub fn zero() -> Self {
        RigidInertia {
            mass: 0.0,
            com: Vector3::zeros(),
            inertia_com: Matrix3::zeros(),
        }
    }

    /// A point mass `mass` (kg) at `p` (m, body frame).
    pub fn point_mass(mass: f64, p: Vector3<f64>) -> Self {
        RigidInertia {
            mass,
            com: p,
            inertia_com: Matrix3::zeros(),
        }
    }

    /// A uniform slender rod of mass `mass` (kg) from `from` to `to` (m, body frame):
    /// I_c = m L²/12 (1 − u uᵀ) with u the unit rod direction.
    pub fn slender_rod(mass: f64, from: Vector3<f64>, to: Vector3<f64>) -> Self {
        let d = to - from;
        let l2 = d.norm_squared();
        let uu = if l2 > 0.0 {
            d * d.transpose() / l2
        } else {
            Matrix3::zeros()
        };
        RigidInertia {
            mass,
            com: (from + to) * 0.5,
            inertia_com: (Matrix3::identity() - uu) * (mass * l2 / 12.0),
        }
    }

    /// A uniform solid box of mass `mass` (kg), edge lengths `size` (m, along the body axes),
    /// centered at `center` (m): I_xx = m (b² + c²)/12 and cyclic.
    pub fn solid_box(mass: f64, size: Vector3<f64>, center: Vector3<f64>) -> Self {
        let s2 = size.component_mul(&size);
        let d = Vector3::new(s2.y + s2.z, s2.x + s2.z, s2.x + s2.y) * (mass / 12.0);
        RigidInertia {
            mass,
            com: center,
            inertia_com: Matrix3::from_diagonal(&d),
        }
    }

    /// Checks the physical consistency: finite entries, m ≥ 0, I_c symmetric (to 1e-9 relative)
    /// with principal moments ≥ 0 satisfying the triangle inequality (to 1e-9 relative).
    /// Returns the reason on failure.
    pub fn check(&self) -> Result<(), &'static str> {
        let finite = self.mass.is_finite()
            && self.com.iter().all(|x| x.is_finite())
            && self.inertia_com.iter().all(|x| x.is_finite());
        if !finite {
            return Err("mass, com and inertia_com must be finite");
        }
        if self.mass < 0.0 {
            return Err("mass must be >= 0 kg");
        }
        let scale = self.inertia_com.abs().max().max(f64::MIN_POSITIVE);
        if (self.inertia_com - self.inertia_com.transpose())
            .abs()
            .max()
            > 1e-9 * scale
        {
            return Err("inertia_com must be symmetric");
        }
        let ev = SymmetricEigen::new(self.inertia_com).eigenvalues;
        let tol = 1e-9 * scale;
        if ev.iter().any(|&l| l < -tol) {
            return Err(
                "inertia_com must be positive semidefinite (principal moments >= 0 kg m^2)",
            );
        }
        if ev[0] > ev[1] + ev[2] + tol || ev[1] > ev[0] + ev[2] + tol || ev[2] > ev[0] + ev[1] + tol
        {
            return Err("principal moments of inertia_com must satisfy the triangle inequality");
        }
        Ok(())
    }

    /// Rotational inertia about the frame origin, kg·m²: I_c + m (|c|² 1 − c cᵀ).
    pub fn inertia_origin(&self) -> Matrix3<f64> {
        let cx = skew(&self.com);
        self.inertia_com - cx * cx * self.mass
    }

    /// Momentum of the body moving with spatial velocity `v` (same frame): I v, kg·m²/s and kg·m/s.
    #[inline]
    pub fn mul_motion(&self, v: &MotionVec) -> ForceVec {
        let mc = self.com * self.mass;
        let lin = v.lin * self.mass - mc.cross(&v.ang);
        let ang = self.inertia_com * v.ang + self.com.cross(&lin);
        ForceVec { ang, lin }
    }

    /// The same inertia as a 6×6 block inertia about the frame origin.
    #[inline]
    pub fn to_articulated(&self) -> ArticulatedInertia {
        let cx = skew(&self.com);
        ArticulatedInertia {
            ang: self.inertia_com - cx * cx * self.mass,
            cross: cx * self.mass,
            lin: Matrix3::identity() * self.mass,
        }
    }

    /// Kinetic energy ½ vᵀ I v, J.
    #[inline]
    pub fn kinetic_energy(&self, v: &MotionVec) -> f64 {
        0.5 * v.dot(&self.mul_motion(v))
    }
}

/// A general symmetric 6×6 spatial inertia (articulated-body inertia) in 3×3 blocks,
/// I^A = [[ang, cross], [crossᵀ, lin]], acting on motion vectors [ω; v].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ArticulatedInertia {
    /// Angular–angular block Ī, kg·m² (symmetric).
    pub ang: Matrix3<f64>,
    /// Angular–linear block H, kg·m.
    pub cross: Matrix3<f64>,
    /// Linear–linear block M, kg (symmetric).
    pub lin: Matrix3<f64>,
}

impl Default for ArticulatedInertia {
    fn default() -> Self {
        ArticulatedInertia::zero()
    }
}

impl ArticulatedInertia {
    /// The zero inertia.
    pub fn zero() -> Self {
        ArticulatedInertia {
            ang: Matrix3::zeros(),
            cross: Matrix3::zeros(),
            lin: Matrix3::zeros(),
        }
    }

    /// I^A v: [Ī ω + H v; Hᵀ ω + M v].
    #[inline]
    pub fn mul_motion(&self, v: &MotionVec) -> ForceVec {
        ForceVec {
            ang: self.ang * v.ang + self.cross * v.lin,
            lin: self.cross.tr_mul(&v.ang) + self.lin * v.lin,
        }
    }

    /// Subtracts the rank-one term u uᵀ / d (the projection step of the articulated-body algorithm),
    /// with `u` given as a force vector [u_ang; u_lin]. The symmetric blocks Ī and M are computed
    /// on one triangle and mirrored, so they stay exactly symmetric.
    #[inline(always)]
    pub fn sub_outer(&mut self, u: &ForceVec, d_inv: f64) {
        let ua = u.ang * d_inv;
        let ul = u.lin * d_inv;
        sub_sym_outer(&mut self.ang, &ua, &u.ang);
        self.cross -= ua * u.lin.transpose();
        sub_sym_outer(&mut self.lin, &ul, &u.lin);
    }

    /// The inertia expressed in the parent frame of `x` (which maps parent → this frame): Xᵀ I^A X.
    #[inline]
    pub fn to_parent(&self, x: &Transform) -> ArticulatedInertia {
        // X = rot(E) · xlt(r): rotate the blocks by E, then shift the origin by r.
        self.rotated(&x.rot).shifted(&x.trans)
    }

    /// The same inertia in axes rotated by E (E maps the new axes' coordinates to these): Eᵀ (·) E
    /// on each block, the congruence for the pure rotation X = rot(E).
    #[inline]
    pub fn rotated(&self, e: &Matrix3<f64>) -> ArticulatedInertia {
        ArticulatedInertia {
            ang: e.tr_mul(&(self.ang * e)),
            cross: e.tr_mul(&(self.cross * e)),
            lin: e.tr_mul(&(self.lin * e)),
        }
    }

    /// [`ArticulatedInertia::rotated`] in place for E a rotation about coordinate axis `k`
    /// (0, 1, 2): in the plane (i, j) = (k+1, k+2) mod 3, E = [[c, s], [−s, c]] (c = cos θ,
    /// s = sin θ for a frame rotated by θ about +e_k). About a quarter of the multiplications of
    /// the general case.
    #[inline(always)]
    pub fn rotate_axis(&mut self, k: usize, c: f64, s: f64) {
        match k {
            0 => self.rotate_plane::<1, 2, 0>(c, s),
            1 => self.rotate_plane::<2, 0, 1>(c, s),
            _ => self.rotate_plane::<0, 1, 2>(c, s),
        }
    }

    /// Eᵀ (·) E on each block for the rotation in the (I, J) plane that keeps axis K.
    #[inline(always)]
    fn rotate_plane<const I: usize, const J: usize, const K: usize>(&mut self, c: f64, s: f64) {
        congruence_sym_plane::<I, J, K>(&mut self.ang, c, s);
        congruence_plane::<I, J>(&mut self.cross, c, s);
        congruence_sym_plane::<I, J, K>(&mut self.lin, c, s);
    }

    /// The projection step of a revolute joint about body axis K, `sub_outer` of U = I^A s for
    /// s = ±e_K (U = ±[column K of Ī; row K of H], `u`) with `d_inv` = 1 / D, D = Ī_KK: the
    /// projected inertia has I_red s = 0, so row and column K of Ī and row K of H are set to zero
    /// rather than computed (they would be rounding noise), and the rest is updated as by
    /// `sub_outer`. The `*_projected` methods take that zero pattern as given.
    #[inline(always)]
    pub fn project_out_axis(&mut self, k: usize, u: &ForceVec, d_inv: f64) {
        match k {
            0 => self.project_out_plane::<1, 2, 0>(u, d_inv),
            1 => self.project_out_plane::<2, 0, 1>(u, d_inv),
            _ => self.project_out_plane::<0, 1, 2>(u, d_inv),
        }
    }

    /// [`ArticulatedInertia::project_out_axis`] with (I, J, K) cyclic.
    #[inline(always)]
    fn project_out_plane<const I: usize, const J: usize, const K: usize>(
        &mut self,
        u: &ForceVec,
        d_inv: f64,
    ) {
        let ua = u.ang * d_inv;
        let ul = u.lin * d_inv;
        let ang = &mut self.ang;
        let ii = ang[(I, I)] - ua[I] * u.ang[I];
        let ij = ang[(I, J)] - ua[I] * u.ang[J];
        let jj = ang[(J, J)] - ua[J] * u.ang[J];
        *ang = Matrix3::zeros();
        ang[(I, I)] = ii;
        ang[(I, J)] = ij;
        ang[(J, I)] = ij;
        ang[(J, J)] = jj;
        for n in 0..3 {
            self.cross[(I, n)] -= ua[I] * u.lin[n];
            self.cross[(J, n)] -= ua[J] * u.lin[n];
            self.cross[(K, n)] = 0.0;
        }
        sub_sym_outer(&mut self.lin, &ul, &u.lin);
    }

    /// I^A v for an inertia projected on axis K ([`ArticulatedInertia::project_out_axis`]):
    /// [`ArticulatedInertia::mul_motion`] without the products of its zero row and column.
    #[inline(always)]
    pub fn mul_motion_projected(&self, k: usize, v: &MotionVec) -> ForceVec {
        match k {
            0 => self.mul_motion_plane::<1, 2, 0>(v),
            1 => self.mul_motion_plane::<2, 0, 1>(v),
            _ => self.mul_motion_plane::<0, 1, 2>(v),
        }
    }

    /// [`ArticulatedInertia::mul_motion_projected`] with (I, J, K) cyclic.
    #[inline(always)]
    fn mul_motion_plane<const I: usize, const J: usize, const K: usize>(
        &self,
        v: &MotionVec,
    ) -> ForceVec {
        let (a, h) = (&self.ang, &self.cross);
        let hv = |r: usize| h[(r, 0)] * v.lin[0] + h[(r, 1)] * v.lin[1] + h[(r, 2)] * v.lin[2];
        let mut ang = Vector3::zeros();
        ang[I] = a[(I, I)] * v.ang[I] + a[(I, J)] * v.ang[J] + hv(I);
        ang[J] = a[(J, I)] * v.ang[I] + a[(J, J)] * v.ang[J] + hv(J);
        let htw = Vector3::new(
            h[(I, 0)] * v.ang[I] + h[(J, 0)] * v.ang[J],
            h[(I, 1)] * v.ang[I] + h[(J, 1)] * v.ang[J],
            h[(I, 2)] * v.ang[I] + h[(J, 2)] * v.ang[J],
        );
        ForceVec {
            ang,
            lin: htw + self.lin * v.lin,
        }
    }

    /// [`ArticulatedInertia::rotate_axis`] about the axis K an inertia is projected on
    /// ([`ArticulatedInertia::project_out_axis`]): the zero row and column stay zero, so only
    /// the (I, J) block of Ī, rows I and J of H and all of M turn.
    #[inline(always)]
    pub fn rotate_projected(&mut self, k: usize, c: f64, s: f64) {
        match k {
            0 => self.rotate_projected_plane::<1, 2, 0>(c, s),
            1 => self.rotate_projected_plane::<2, 0, 1>(c, s),
            _ => self.rotate_projected_plane::<0, 1, 2>(c, s),
        }
    }

    /// [`ArticulatedInertia::rotate_projected`] with (I, J, K) cyclic.
    #[inline(always)]
    fn rotate_projected_plane<const I: usize, const J: usize, const K: usize>(
        &mut self,
        c: f64,
        s: f64,
    ) {
        let a = &mut self.ang;
        let (aii, aij, ajj) = (a[(I, I)], a[(I, J)], a[(J, J)]);
        let (bii, bij) = (c * aii - s * aij, s * aii + c * aij);
        let (bji, bjj) = (c * aij - s * ajj, s * aij + c * ajj);
        let ij = c * bij - s * bjj;
        a[(I, I)] = c * bii - s * bji;
        a[(I, J)] = ij;
        a[(J, I)] = ij;
        a[(J, J)] = s * bij + c * bjj;
        let h = &mut self.cross;
        // H E: columns I and J mix, on rows I and J (row K is zero); then Eᵀ (H E): rows I and J.
        for m in [I, J] {
            let (hi, hj) = (h[(m, I)], h[(m, J)]);
            h[(m, I)] = c * hi - s * hj;
            h[(m, J)] = s * hi + c * hj;
        }
        for n in 0..3 {
            let (bi, bj) = (h[(I, n)], h[(J, n)]);
            h[(I, n)] = c * bi - s * bj;
            h[(J, n)] = s * bi + c * bj;
        }
        congruence_sym_plane::<I, J, K>(&mut self.lin, c, s);
    }

    /// The same inertia about an origin moved by `r` (m, these coordinates): xlt(r)ᵀ I^A xlt(r),
    /// i.e. Ī' = Ī − H' r× + r× Hᵀ, H' = H + r× M, M' = M.
    #[inline]
    pub fn shifted(&self, r: &Vector3<f64>) -> ArticulatedInertia {
        let mut out = *self;
        out.shift(r);
        out
    }

    /// [`ArticulatedInertia::shifted`] in place. With P = r× M and T = r× Hᵀ,
    /// Ī' = Ī + T + Tᵀ − P r× (symmetric: computed on one triangle and mirrored).
    #[inline(always)]
    pub fn shift(&mut self, r: &Vector3<f64>) {
        // r× A = [r × a_col]; A r× = [a_row × r] row by row.
        let p = cross_columns(r, &self.lin);
        let t = cross_columns(r, &self.cross.transpose());
        let pr = |m: usize, n: usize| {
            // (P r×)_mn = (row m of P × r)_n.
            let (a, b) = ((n + 1) % 3, (n + 2) % 3);
            p[(m, a)] * r[b] - p[(m, b)] * r[a]
        };
        for m in 0..3 {
            for n in m..3 {
                let v = self.ang[(m, n)] + t[(m, n)] + t[(n, m)] - pr(m, n);
                self.ang[(m, n)] = v;
                self.ang[(n, m)] = v;
            }
        }
        self.cross += p;
    }

    /// [`ArticulatedInertia::shift`] for r = ρ e_k (a hinge offset along a body axis): with
    /// r× zero on axis k, most of the products vanish.
    #[inline(always)]
    pub fn shift_axis(&mut self, k: usize, rho: f64) {
        match k {
            0 => self.shift_plane::<1, 2, 0>(rho),
            1 => self.shift_plane::<2, 0, 1>(rho),
            _ => self.shift_plane::<0, 1, 2>(rho),
        }
    }

    /// The shift by r = ρ e_K, (I, J, K) cyclic: r× v has (r× v)_I = −ρ v_J, (r× v)_J = ρ v_I.
    #[inline(always)]
    fn shift_plane<const I: usize, const J: usize, const K: usize>(&mut self, rho: f64) {
        let (m, h) = (self.lin, self.cross);
        // T = r× Hᵀ: row I = −ρ (column J of H)ᵀ, row J = ρ (column I of H)ᵀ, row K = 0.
        let ti = |n: usize| -rho * h[(n, J)];
        let tj = |n: usize| rho * h[(n, I)];
        // P r× = r× M r×: ρ² [[−M_JJ, M_JI], [M_IJ, −M_II]] on rows and columns (I, J), zero on K.
        let rho2 = rho * rho;
        let ang = &mut self.ang;
        // Ī' = Ī + T + Tᵀ − P r×; Ī'_KK is unchanged (row K of T is zero).
        let ki = ang[(K, I)] + ti(K);
        let kj = ang[(K, J)] + tj(K);
        ang[(K, I)] = ki;
        ang[(I, K)] = ki;
        ang[(K, J)] = kj;
        ang[(J, K)] = kj;
        let ii = ang[(I, I)] + 2.0 * ti(I) + rho2 * m[(J, J)];
        let jj = ang[(J, J)] + 2.0 * tj(J) + rho2 * m[(I, I)];
        let ij = ang[(I, J)] + ti(J) + tj(I) - rho2 * m[(J, I)];
        ang[(I, I)] = ii;
        ang[(J, J)] = jj;
        ang[(I, J)] = ij;
        ang[(J, I)] = ij;
        // H' = H + r× M: rows I and J of M, crossed.
        for n in 0..3 {
            self.cross[(I, n)] -= rho * m[(J, n)];
            self.cross[(J, n)] += rho * m[(I, n)];
        }
    }

    /// The full 6×6 matrix [[Ī, H], [Hᵀ, M]].
    pub fn to_matrix6(&self) -> Matrix6<f64> {
        let mut out = Matrix6::zeros();
        out.fixed_view_mut::<3, 3>(0, 0).copy_from(&self.ang);
        out.fixed_view_mut::<3, 3>(0, 3).copy_from(&self.cross);
        out.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&self.cross.transpose());
        out.fixed_view_mut::<3, 3>(3, 3).copy_from(&self.lin);
        out
    }

    /// From a symmetric 6×6 matrix (the lower-left block is taken as the transpose of the upper-right).
    pub fn from_matrix6(m: &Matrix6<f64>) -> Self {
        ArticulatedInertia {
            ang: m.fixed_view::<3, 3>(0, 0).into_owned(),
            cross: m.fixed_view::<3, 3>(0, 3).into_owned(),
            lin: m.fixed_view::<3, 3>(3, 3).into_owned(),
        }
    }
}

/// r× A: each column of A crossed by r from the left.
#[inline]
fn cross_columns(r: &Vector3<f64>, a: &Matrix3<f64>) -> Matrix3<f64> {
    let c0 = r.cross(&a.column(0).into_owned());
    let c1 = r.cross(&a.column(1).into_owned());
    let c2 = r.cross(&a.column(2).into_owned());
    Matrix3::from_columns(&[c0, c1, c2])
}

/// A −= a bᵀ for a symmetric A whose update a bᵀ is symmetric (a ∥ b): one triangle, mirrored.
#[inline(always)]
fn sub_sym_outer(m: &mut Matrix3<f64>, a: &Vector3<f64>, b: &Vector3<f64>) {
    for i in 0..3 {
        for j in i..3 {
            let v = m[(i, j)] - a[i] * b[j];
            m[(i, j)] = v;
            m[(j, i)] = v;
        }
    }
}

/// A ← Eᵀ A E for a rotation in the (I, J) plane: E_II = E_JJ = c, E_IJ = s, E_JI = −s.
#[inline(always)]
fn congruence_plane<const I: usize, const J: usize>(a: &mut Matrix3<f64>, c: f64, s: f64) {
    // A E: columns I and J mix.
    for m in 0..3 {
        let (ai, aj) = (a[(m, I)], a[(m, J)]);
        a[(m, I)] = c * ai - s * aj;
        a[(m, J)] = s * ai + c * aj;
    }
    // Eᵀ (A E): rows I and J mix the same way.
    for n in 0..3 {
        let (bi, bj) = (a[(I, n)], a[(J, n)]);
        a[(I, n)] = c * bi - s * bj;
        a[(J, n)] = s * bi + c * bj;
    }
}

/// [`congruence_plane`] for a symmetric A (K the axis the rotation keeps): the K row mixes as a
/// vector, the (I, J) block as a 2×2 congruence; the result is mirrored, so exactly symmetric.
#[inline(always)]
fn congruence_sym_plane<const I: usize, const J: usize, const K: usize>(
    a: &mut Matrix3<f64>,
    c: f64,
    s: f64,
) {
    let (aki, akj) = (a[(K, I)], a[(K, J)]);
    let ki = c * aki - s * akj;
    let kj = s * aki + c * akj;
    let (aii, aij, ajj) = (a[(I, I)], a[(I, J)], a[(J, J)]);
    // Rows: (c, −s)·(·) and (s, c)·(·) of the columns mixed the same way.
    let (bii, bij) = (c * aii - s * aij, s * aii + c * aij);
    let (bji, bjj) = (c * aij - s * ajj, s * aij + c * ajj);
    let ii = c * bii - s * bji;
    let ij = c * bij - s * bjj;
    let jj = s * bij + c * bjj;
    a[(K, I)] = ki;
    a[(I, K)] = ki;
    a[(K, J)] = kj;
    a[(J, K)] = kj;
    a[(I, I)] = ii;
    a[(I, J)] = ij;
    a[(J, I)] = ij;
    a[(J, J)] = jj;
}

impl Add for ArticulatedInertia {
    type Output = ArticulatedInertia;
    #[inline]
    fn add(self, o: ArticulatedInertia) -> ArticulatedInertia {
        ArticulatedInertia {
            ang: self.ang + o.ang,
            cross: self.cross + o.cross,
            lin: self.lin + o.lin,
        }
    }
}

impl AddAssign for ArticulatedInertia {
    #[inline]
    fn add_assign(&mut self, o: ArticulatedInertia) {
        self.ang += o.ang;
        self.cross += o.cross;
        self.lin += o.lin;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Vector6;

    fn x_matrix(x: &Transform) -> Matrix6<f64> {
        let mut m = Matrix6::zeros();
        m.fixed_view_mut::<3, 3>(0, 0).copy_from(&x.rot);
        m.fixed_view_mut::<3, 3>(3, 3).copy_from(&x.rot);
        m.fixed_view_mut::<3, 3>(3, 0)
            .copy_from(&(-x.rot * skew(&x.trans)));
        m
    }

    #[test]
    fn rigid_inertia_matches_featherstone_matrix_and_energy() {
        let i = RigidInertia::new(
            2.5,
            Vector3::new(0.3, -0.2, 0.1),
            Matrix3::new(0.4, 0.01, -0.02, 0.01, 0.5, 0.03, -0.02, 0.03, 0.6),
        );
        i.check().unwrap();
        let v = MotionVec::from_vector6(&Vector6::new(0.7, -0.3, 1.2, 0.4, 0.9, -0.5));
        let m6 = i.to_articulated().to_matrix6();
        assert!((i.mul_motion(&v).to_vector6() - m6 * v.to_vector6()).norm() < 1e-14);
        // ½ m |v_c|² + ½ ωᵀ I_c ω with v_c = v + ω × c.
        let vc = v.lin + v.ang.cross(&i.com);
        let ke = 0.5 * i.mass * vc.norm_squared() + 0.5 * v.ang.dot(&(i.inertia_com * v.ang));
        assert!((i.kinetic_energy(&v) - ke).abs() < 1e-14);
    }

    #[test]
    fn to_parent_is_xt_i_x() {
        let i = RigidInertia::slender_rod(
            1.3,
            Vector3::new(0.1, 0.0, 0.0),
            Vector3::new(2.0, 0.3, -0.1),
        )
        .to_articulated();
        let x = Transform::rotation_about(Vector3::new(0.3, 1.0, -0.2), 0.9)
            * Transform::translation(Vector3::new(0.5, -0.4, 1.5));
        let xm = x_matrix(&x);
        let expect = xm.transpose() * i.to_matrix6() * xm;
        assert!((i.to_parent(&x).to_matrix6() - expect).norm() < 1e-13);
    }

    #[test]
    fn axis_rotation_matches_the_general_congruence() {
        let i = RigidInertia::slender_rod(
            1.3,
            Vector3::new(0.1, 0.2, 0.0),
            Vector3::new(2.0, 0.3, -0.1),
        )
        .to_articulated();
        for (k, axis) in [Vector3::x(), Vector3::y(), Vector3::z()]
            .into_iter()
            .enumerate()
        {
            for theta in [0.3, -1.7] {
                let e = Transform::rotation_about(axis, theta).rot;
                let mut fast = i;
                fast.rotate_axis(k, theta.cos(), theta.sin());
                assert!((fast.to_matrix6() - i.rotated(&e).to_matrix6()).norm() < 1e-14);
            }
        }
    }

    #[test]
    fn axis_shift_matches_the_general_shift() {
        let mut i = RigidInertia::slender_rod(
            1.3,
            Vector3::new(0.1, 0.2, 0.0),
            Vector3::new(2.0, 0.3, -0.1),
        )
        .to_articulated();
        // An articulated inertia with a general H and M (a projection of a rigid one).
        i.sub_outer(
            &ForceVec {
                ang: Vector3::new(0.2, -0.1, 0.3),
                lin: Vector3::new(0.05, 0.4, -0.2),
            },
            0.7,
        );
        for k in 0..3 {
            for rho in [0.35, -1.2] {
                let mut r = Vector3::zeros();
                r[k] = rho;
                let mut fast = i;
                fast.shift_axis(k, rho);
                let expect = i.shifted(&r).to_matrix6();
                assert!((fast.to_matrix6() - expect).norm() < 1e-13 * expect.norm());
                let xm = x_matrix(&Transform::translation(r));
                let direct = xm.transpose() * i.to_matrix6() * xm;
                assert!((fast.to_matrix6() - direct).norm() < 1e-13 * direct.norm());
            }
        }
    }

    /// The projection on a body axis and the products and rotation that take its zero row and
    /// column as given, against the general `sub_outer`, `mul_motion` and `rotated`.
    #[test]
    fn axis_projection_matches_the_general_projection() {
        let mut i = RigidInertia::slender_rod(
            1.3,
            Vector3::new(0.1, 0.2, -0.05),
            Vector3::new(2.0, 0.3, -0.1),
        )
        .to_articulated();
        // A general articulated inertia (a projection of a rigid one) with every entry nonzero.
        i.sub_outer(
            &ForceVec {
                ang: Vector3::new(0.2, -0.1, 0.3),
                lin: Vector3::new(0.05, 0.4, -0.2),
            },
            0.7,
        );
        let m = MotionVec::from_vector6(&Vector6::new(0.7, -0.3, 1.2, 0.4, 0.9, -0.5));
        for (k, axis) in [Vector3::x(), Vector3::y(), Vector3::z()]
            .into_iter()
            .enumerate()
        {
            for sign in [1.0, -1.0] {
                let s6 = {
                    let mut s = Vector6::zeros();
                    s[k] = sign;
                    s
                };
                let u6 = i.to_matrix6() * s6;
                let u = ForceVec::from_vector6(&u6);
                let d_inv = 1.0 / s6.dot(&u6);
                let mut general = i;
                general.sub_outer(&u, d_inv);
                let mut fast = i;
                fast.project_out_axis(k, &u, d_inv);
                let scale = general.to_matrix6().norm();
                assert!((fast.to_matrix6() - general.to_matrix6()).norm() < 1e-14 * scale);
                // I_red s = 0 exactly.
                assert_eq!(fast.to_matrix6() * s6, Vector6::zeros());
                let f = fast.mul_motion_projected(k, &m).to_vector6();
                let expect = general.mul_motion(&m).to_vector6();
                assert!((f - expect).norm() < 1e-14 * expect.norm());
                for theta in [0.3, -1.7] {
                    let e = Transform::rotation_about(axis, theta).rot;
                    let mut turned = fast;
                    turned.rotate_projected(k, theta.cos(), theta.sin());
                    let expect = general.rotated(&e).to_matrix6();
                    assert!((turned.to_matrix6() - expect).norm() < 1e-14 * expect.norm());
                    assert_eq!(turned.to_matrix6() * s6, Vector6::zeros());
                }
            }
        }
    }

    #[test]
    fn check_rejects_unphysical_inertia() {
        assert!(
            RigidInertia::point_mass(-1.0, Vector3::zeros())
                .check()
                .is_err()
        );
        let bad = RigidInertia::new(
            1.0,
            Vector3::zeros(),
            Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, 3.0)),
        );
        assert!(bad.check().is_err());
        assert!(
            RigidInertia::solid_box(2.0, Vector3::new(1.0, 2.0, 3.0), Vector3::zeros())
                .check()
                .is_ok()
        );
    }
}
