//! Small systems with closed-form answers, shared by the analysis tests.

use super::{BladeDof, DofInfo, DofRole, Linearizable};
use crate::integrate::{System, SystemError};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::TAU;

/// ẋ = A x (+ B u): an LTI system.
pub struct Lti {
    pub a: DMatrix<f64>,
}

impl System for Lti {
    fn state_len(&self) -> usize {
        self.a.nrows()
    }
    fn derivative(&mut self, _t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SystemError> {
        let n = self.a.nrows();
        for r in 0..n {
            dxdt[r] = (0..n).map(|c| self.a[(r, c)] * x[c]).sum();
        }
        Ok(())
    }
}
impl Linearizable for Lti {}

/// Pendulum m L² θ̈ = −m g L sin θ − c θ̇ + u; output: tip position (L sin θ, −L cos θ).
pub struct Pendulum {
    pub m: f64,
    pub l: f64,
    pub g: f64,
    pub c: f64,
    pub u: f64,
}

impl System for Pendulum {
    fn state_len(&self) -> usize {
        2
    }
    fn derivative(&mut self, _t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SystemError> {
        let ml2 = self.m * self.l * self.l;
        dxdt[0] = x[1];
        dxdt[1] = (-self.m * self.g * self.l * x[0].sin() - self.c * x[1] + self.u) / ml2;
        Ok(())
    }
    fn state_name(&self, i: usize) -> String {
        ["theta", "theta_rate"][i].into()
    }
}

impl Linearizable for Pendulum {
    fn input_len(&self) -> usize {
        1
    }
    fn inputs(&self, u: &mut [f64]) {
        u[0] = self.u;
    }
    fn set_inputs(&mut self, u: &[f64]) -> Result<(), SystemError> {
        self.u = u[0];
        Ok(())
    }
    fn output_len(&self) -> usize {
        2
    }
    fn outputs(&mut self, _t: f64, x: &[f64], y: &mut [f64]) -> Result<(), SystemError> {
        y[0] = self.l * x[0].sin();
        y[1] = -self.l * x[0].cos();
        Ok(())
    }
    fn output_name(&self, i: usize) -> String {
        ["tip x (m)", "tip z (m)"][i].into()
    }
}

/// Mathieu equation ẍ + (a − 2q cos 2t) x = 0 (period π).
pub struct Mathieu {
    pub a: f64,
    pub q: f64,
}

impl System for Mathieu {
    fn state_len(&self) -> usize {
        2
    }
    fn derivative(&mut self, t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SystemError> {
        dxdt[0] = x[1];
        dxdt[1] = -(self.a - 2.0 * self.q * (2.0 * t).cos()) * x[0];
        Ok(())
    }
}
impl Linearizable for Mathieu {}

/// Coleman's ground-resonance model, linearized in blade coordinates (periodic coefficients):
/// a hub of mass M on isotropic springs k (dampers c_h) in x and y, N blades with point masses
/// m at distance r outboard of lag hinges at offset e, lag dampers c_k, rotor turning at a
/// prescribed speed Ω (azimuth ψ a state with ψ̇ = Ω).
///
/// State: [x, y, ζ_0..ζ_{N−1}, ẋ, ẏ, ζ̇_0.., ψ].
pub struct ColemanRotor {
    pub n_blades: usize,
    pub hub_mass: f64,
    pub k: f64,
    pub c_hub: f64,
    pub m: f64,
    pub r: f64,
    pub e: f64,
    pub c_lag: Vec<f64>,
    pub omega: f64,
}

impl ColemanRotor {
    /// A Hammond-like four-bladed rotor (illustrative numbers, not Hammond's).
    pub fn hammond_like(omega: f64, c_lag: f64) -> Self {
        Self {
            n_blades: 4,
            hub_mass: 8000.0,
            k: 1.2e6,
            c_hub: 0.0,
            m: 95.0,
            r: 2.5,
            e: 0.3,
            c_lag: vec![c_lag; 4],
            omega,
        }
    }
    pub fn ndof(&self) -> usize {
        self.n_blades + 2
    }
    pub fn hub_frequency(&self) -> f64 {
        (self.k / (self.hub_mass + self.n_blades as f64 * self.m)).sqrt()
    }
    pub fn nu_lag(&self) -> f64 {
        (self.e / self.r).sqrt()
    }
}

impl System for ColemanRotor {
    fn state_len(&self) -> usize {
        2 * self.ndof() + 1
    }
    fn derivative(&mut self, _t: f64, x: &[f64], dxdt: &mut [f64]) -> Result<(), SystemError> {
        let nd = self.ndof();
        let nb = self.n_blades;
        let psi = x[2 * nd];
        let (w, m, r) = (self.omega, self.m, self.r);
        let mt = self.hub_mass + nb as f64 * m;
        let inertia = m * r * r;
        let mut mm = DMatrix::<f64>::zeros(nd, nd);
        let mut rhs = DVector::<f64>::zeros(nd);
        mm[(0, 0)] = mt;
        mm[(1, 1)] = mt;
        rhs[0] = -self.k * x[0] - self.c_hub * x[nd];
        rhs[1] = -self.k * x[1] - self.c_hub * x[nd + 1];
        for b in 0..nb {
            let pk = psi + TAU * b as f64 / nb as f64;
            let (s, c) = pk.sin_cos();
            let (z, zd) = (x[2 + b], x[nd + 2 + b]);
            mm[(0, 2 + b)] = -m * r * s;
            mm[(1, 2 + b)] = m * r * c;
            mm[(2 + b, 0)] = -m * r * s;
            mm[(2 + b, 1)] = m * r * c;
            mm[(2 + b, 2 + b)] = inertia;
            rhs[0] += m * r * (2.0 * w * zd * c - w * w * z * s);
            rhs[1] += m * r * (2.0 * w * zd * s + w * w * z * c);
            rhs[2 + b] = -self.c_lag[b] * zd - w * w * self.e * m * r * z;
        }
        let acc = mm
            .lu()
            .solve(&rhs)
            .ok_or_else(|| SystemError("singular mass matrix".into()))?;
        for i in 0..nd {
            dxdt[i] = x[nd + i];
            dxdt[nd + i] = acc[i];
        }
        dxdt[2 * nd] = w;
        Ok(())
    }
    fn state_name(&self, i: usize) -> String {
        let nd = self.ndof();
        let base = |j: usize| {
            if j == 0 {
                "hub x".to_string()
            } else if j == 1 {
                "hub y".into()
            } else {
                format!("blade {} lag", j - 2)
            }
        };
        if i < nd {
            base(i)
        } else if i < 2 * nd {
            format!("{} rate", base(i - nd))
        } else {
            "azimuth".into()
        }
    }
}

impl Linearizable for ColemanRotor {
    fn dofs(&self) -> Vec<DofInfo> {
        let nd = self.ndof();
        let mut d = vec![
            DofInfo::plain("hub x", 0, Some(nd), self.hub_mass),
            DofInfo::plain("hub y", 1, Some(nd + 1), self.hub_mass),
        ];
        for b in 0..self.n_blades {
            let mut info = DofInfo::plain(
                format!("blade {b} lag"),
                2 + b,
                Some(nd + 2 + b),
                self.m * self.r * self.r,
            )
            .with_role(DofRole::Blade);
            info.blade = Some(BladeDof {
                rotor: 0,
                blade: b,
                n_blades: self.n_blades,
                motion: "lag".into(),
            });
            d.push(info);
        }
        d.push(DofInfo::plain("azimuth", 2 * nd, None, 1.0));
        d
    }
    fn rotor_speed(&self, _x: &[f64], rotor: usize) -> Option<f64> {
        (rotor == 0).then_some(self.omega)
    }
    fn rotor_azimuth(&self, x: &[f64], rotor: usize) -> Option<f64> {
        (rotor == 0).then_some(x[2 * self.ndof()])
    }
}
