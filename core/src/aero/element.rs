//! Blade-element loads of one section, and the stations along a span.

use super::airfoil::{Coefficients, Lookup, Polar, table, thin};
use super::angle::atan2;
use nalgebra::Vector3;

/// The aerodynamic load of one section per unit span.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SectionLoad {
    /// Force per unit span, N/m, section axes (x span, y leading edge, z normal).
    pub force: Vector3<f64>,
    /// Pitching moment per unit span about the span axis (x), N·m/m, positive nose up.
    pub moment: f64,
    /// Angle of attack α, rad, in (−π, π] before the extra pitch is added (0 with no flow).
    pub alpha: f64,
}

/// The load per unit span of a section of chord `chord` (m) in air of density `rho` (kg/m³)
/// whose relative air velocity is `w` (air minus section, m/s, section axes), with its chord
/// pitched nose up by `pitch` (rad) from the section axes (twist, a prescribed pitch); only the
/// share `lift_share` of its lift and moment acts (tip loss, [`Station::lift_share`]).
///
/// With U² = w_y² + w_z², α = atan2(w_z, −w_y) + `pitch`, q = ½ρU² and s = `lift_share`:
/// F_y = ½ρcU (s C_L w_z + C_D w_y), F_z = ½ρcU (−s C_L w_y + C_D w_z), M_x = s q c² C_M.
pub fn section_load(
    polar: &Polar,
    rho: f64,
    chord: f64,
    pitch: f64,
    lift_share: f64,
    w: Vector3<f64>,
) -> SectionLoad {
    let u2 = w.y * w.y + w.z * w.z;
    if u2 == 0.0 {
        return SectionLoad::default();
    }
    let u = u2.sqrt();
    let inflow = w.z.atan2(-w.y);
    let c = polar.coefficients(inflow + pitch);
    let k = 0.5 * rho * chord * u;
    let lift = lift_share * c.lift;
    SectionLoad {
        force: Vector3::new(
            0.0,
            k * (lift * w.z + c.drag * w.y),
            k * (-lift * w.y + c.drag * w.z),
        ),
        moment: lift_share * k * u * chord * c.moment,
        alpha: inflow,
    }
}

/// One blade-element station: a strip of the span.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Station {
    /// Radius of the strip's midpoint from the shaft, m (measured along the undeflected span).
    pub radius: f64,
    /// Width of the strip, m.
    pub width: f64,
    /// Share of the strip that carries lift, in [0, 1]: the part inboard of the tip-loss radius
    /// B·R (drag acts on the whole strip).
    pub lift_share: f64,
}

/// `count` strips of equal width from `root` to `tip` (m from the shaft), each at its midpoint
/// (the midpoint rule: for a smooth load the sum's error falls as 1/count²), and lift only
/// inboard of `tip_loss` × `tip` (Prandtl's tip loss in its simple form; 1 for none).
pub fn stations(root: f64, tip: f64, count: usize, tip_loss: f64) -> Vec<Station> {
    let width = (tip - root) / count as f64;
    let lift_edge = tip_loss * tip;
    (0..count)
        .map(|k| {
            let inner = root + k as f64 * width;
            let outer = inner + width;
            let lifting = (lift_edge.min(outer) - inner).max(0.0);
            Station {
                radius: inner + 0.5 * width,
                width,
                lift_share: if width > 0.0 { lifting / width } else { 0.0 },
            }
        })
        .collect()
}

/// A station prepared for a straight rigid blade: its distance `span` (m) from the blade-frame
/// origin along x, its width (m), lift share and twist (rad).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BladeStation {
    /// Distance from the blade-frame origin along the span axis, m.
    pub span: f64,
    /// Strip width, m.
    pub width: f64,
    /// Share of the strip that carries lift (tip loss).
    pub lift_share: f64,
    /// Built-in pitch of the strip (twist), rad.
    pub twist: f64,
}

/// Strips per pass of [`blade_load`] (its scratch arrays live on the stack).
const CHUNK: usize = 16;

/// The resultant load on a straight rigid blade, blade axes, about the blade-frame origin.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BladeLoad {
    /// Force, N.
    pub force: Vector3<f64>,
    /// Moment about the blade-frame origin, N·m.
    pub moment: Vector3<f64>,
}

/// The strip loads of a straight rigid blade summed into one wrench (blade axes: x span, y leading
/// edge, z normal; origin on the span axis). `air` is the air velocity at the origin (uniform over
/// the blade), `v0` and `w` the origin's velocity and the blade's angular velocity (all blade
/// axes, m/s and rad/s), `pitch` a pitch added to every strip (rad). The strip at span s sees
/// w = air − (v0 + w × (s, 0, 0)); the span-wise component carries no load, so only the y and z
/// parts are formed. Same loads as [`section_load`] per strip, times its width.
#[allow(clippy::too_many_arguments)]
pub fn blade_load(
    polar: &Polar,
    rho: f64,
    chord: f64,
    pitch: f64,
    stations: &[BladeStation],
    air: Vector3<f64>,
    v0: Vector3<f64>,
    w: Vector3<f64>,
) -> BladeLoad {
    // One loop per kind of airfoil, with its look-up inlined.
    match polar.lookup() {
        Lookup::Thin { lift_slope, drag } => strips(
            |a| thin(lift_slope, drag, a),
            (rho, chord, pitch),
            stations,
            (air, v0, w),
        ),
        Lookup::Table(samples) => strips(
            |a| table(samples, a),
            (rho, chord, pitch),
            stations,
            (air, v0, w),
        ),
    }
}

/// [`blade_load`] with the airfoil's look-up `lookup` (coefficients at an angle of attack, rad).
#[inline(always)]
fn strips(
    lookup: impl Fn(f64) -> Coefficients,
    (rho, chord, pitch): (f64, f64, f64),
    stations: &[BladeStation],
    (air, v0, w): (Vector3<f64>, Vector3<f64>, Vector3<f64>),
) -> BladeLoad {
    let (base_y, base_z) = (air.y - v0.y, air.z - v0.z);
    let (mut fy, mut fz, mut mx, mut my, mut mz) = (0.0, 0.0, 0.0, 0.0, 0.0);
    let half_rho_c = 0.5 * rho * chord;
    // Two passes per chunk of strips: the first (relative velocity, speed, angle of attack) has
    // no dependence from strip to strip, so the processor overlaps the strips' long chains of
    // square root and arc tangent; the second looks the coefficients up and sums the loads.
    for chunk in stations.chunks(CHUNK) {
        let (mut wy, mut wz) = ([0.0; CHUNK], [0.0; CHUNK]);
        let (mut speed, mut alpha) = ([0.0; CHUNK], [0.0; CHUNK]);
        for (j, st) in chunk.iter().enumerate() {
            let (y, z) = (base_y - w.z * st.span, base_z + w.y * st.span);
            wy[j] = y;
            wz[j] = z;
            speed[j] = (y * y + z * z).sqrt();
            alpha[j] = atan2(z, -y) + pitch + st.twist;
        }
        for (j, st) in chunk.iter().enumerate() {
            let u = speed[j];
            if u == 0.0 {
                continue;
            }
            let c = lookup(alpha[j]);
            let (wy, wz, s) = (wy[j], wz[j], st.span);
            let k = half_rho_c * u * st.width;
            let lift = st.lift_share * c.lift;
            let sy = k * (lift * wz + c.drag * wy);
            let sz = k * (-lift * wy + c.drag * wz);
            fy += sy;
            fz += sz;
            mx += st.lift_share * k * u * chord * c.moment;
            my -= s * sz;
            mz += s * sy;
        }
    }
    BladeLoad {
        force: Vector3::new(0.0, fy, fz),
        moment: Vector3::new(mx, my, mz),
    }
}
