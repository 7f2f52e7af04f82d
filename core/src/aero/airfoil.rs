//! Airfoil coefficients over the whole circle of angle of attack.

use super::naca23012;
use std::f64::consts::{FRAC_PI_2, PI};

/// Which airfoil a blade has.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Airfoil {
    /// A linear thin airfoil, the closed-form reference: C_L = a α, C_D = `drag`, C_M = 0, with
    /// α taken modulo π into [−π/2, π/2) (flow from the trailing edge sees a mirrored plate).
    /// No stall: meant for the small angles of the classical formulas.
    Thin {
        /// Lift-curve slope a, 1/rad.
        lift_slope: f64,
        /// Profile drag coefficient C_D0, constant.
        drag: f64,
    },
    /// The NACA 23012 over −180°…180° (see [`naca23012`](super::naca23012) for the data and
    /// its sources): attached flow, stall near 16°, flat-plate flow beyond, and reverse flow.
    Naca23012,
}

/// Lift, drag and quarter-chord pitching-moment coefficients (–).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Coefficients {
    /// Lift coefficient C_L, normal to the flow.
    pub lift: f64,
    /// Drag coefficient C_D, along the flow.
    pub drag: f64,
    /// Pitching-moment coefficient C_M about the quarter chord, positive nose up.
    pub moment: f64,
}

/// Grid step of the resampled tables, degrees: every knot of the source tables lies on it, so
/// linear interpolation on the grid is the source's own piecewise-linear curve.
const GRID_DEG: f64 = 0.25;

/// An airfoil ready for fast look-ups: the thin airfoil's formula, or a table resampled on a
/// uniform grid over [−180°, 180°] (one multiply and one index per look-up).
#[derive(Clone, Debug)]
pub struct Polar {
    kind: PolarKind,
}

#[derive(Clone, Debug)]
enum PolarKind {
    Thin {
        lift_slope: f64,
        drag: f64,
    },
    /// Samples every [`GRID_DEG`] from −180°, interleaved (C_L, C_D, C_M) so that one look-up
    /// touches one cache line.
    Table {
        samples: Vec<[f64; 3]>,
    },
}

/// Wraps an angle to [−π, π).
fn wrap(a: f64) -> f64 {
    (a + PI).rem_euclid(2.0 * PI) - PI
}

impl Polar {
    /// The polar of `airfoil`.
    pub fn new(airfoil: &Airfoil) -> Self {
        let kind = match *airfoil {
            Airfoil::Thin { lift_slope, drag } => PolarKind::Thin { lift_slope, drag },
            Airfoil::Naca23012 => {
                let samples = naca23012::sampled(GRID_DEG)
                    .iter()
                    .map(|(_, c)| [c.lift, c.drag, c.moment])
                    .collect();
                PolarKind::Table { samples }
            }
        };
        Polar { kind }
    }

    /// The coefficients at angle of attack `alpha` (rad, any value: taken modulo 2π).
    #[inline]
    pub fn coefficients(&self, alpha: f64) -> Coefficients {
        match &self.kind {
            PolarKind::Thin { lift_slope, drag } => thin(*lift_slope, *drag, alpha),
            PolarKind::Table { samples } => table(samples, alpha),
        }
    }

    /// The look-up by kind, for a loop over many strips that matches once and inlines it.
    #[inline]
    pub(crate) fn lookup(&self) -> Lookup<'_> {
        match &self.kind {
            PolarKind::Thin { lift_slope, drag } => Lookup::Thin {
                lift_slope: *lift_slope,
                drag: *drag,
            },
            PolarKind::Table { samples } => Lookup::Table(samples),
        }
    }
}

/// A polar's look-up by kind (see [`Polar::lookup`]): [`thin`] or [`table`].
#[derive(Clone, Copy, Debug)]
pub(crate) enum Lookup<'a> {
    /// The thin airfoil's lift slope (1/rad) and drag.
    Thin { lift_slope: f64, drag: f64 },
    /// The resampled table.
    Table(&'a [[f64; 3]]),
}

/// The thin airfoil of lift slope `lift_slope` (1/rad) and drag `drag` at `alpha` (rad).
#[inline]
pub(crate) fn thin(lift_slope: f64, drag: f64, alpha: f64) -> Coefficients {
    let a = (alpha + FRAC_PI_2).rem_euclid(PI) - FRAC_PI_2;
    Coefficients {
        lift: lift_slope * a,
        drag,
        moment: 0.0,
    }
}

/// Linear interpolation in `samples` (every [`GRID_DEG`] from −180°) at `alpha` (rad).
#[inline]
pub(crate) fn table(samples: &[[f64; 3]], alpha: f64) -> Coefficients {
    // α from atan2 plus a pitch lies within a turn of [−π, π): wrap by adding or subtracting
    // turns (no division on the common path).
    let mut a = alpha;
    if !(-PI..PI).contains(&a) {
        a = wrap(a);
    }
    let x = (a + PI) * (1.0 / GRID_DEG.to_radians());
    let i = (x as usize).min(samples.len() - 2);
    let s = x - i as f64;
    let (c0, c1) = (&samples[i], &samples[i + 1]);
    Coefficients {
        lift: c0[0] + s * (c1[0] - c0[0]),
        drag: c0[1] + s * (c1[1] - c0[1]),
        moment: c0[2] + s * (c1[2] - c0[2]),
    }
}
