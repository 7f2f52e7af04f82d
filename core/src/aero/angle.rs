//! The arc tangent of the angle of attack, written for the blade-element loop.

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, FRAC_PI_8, PI};

/// tan(π/16): below it the reduced argument is t itself.
const TAN_PI_16: f64 = 0.198_912_367_379_658;
/// tan(π/8), the centre of the middle interval.
const TAN_PI_8: f64 = 0.414_213_562_373_095;
/// tan(3π/16): above it the reduction is about π/4.
const TAN_3PI_16: f64 = 0.668_178_637_919_299;

/// atan2(y, x) in (−π, π] for finite arguments, within a few units in the last place of
/// `f64::atan2` (tested), and with no branch: the selections below compile to blends, so a loop
/// over independent strips of a blade runs two of them at once in SIMD lanes.
///
/// With t = min(|x|, |y|)/max(|x|, |y|) ∈ [0, 1], atan t = c + atan z, where c is the nearest of
/// 0, π/8 and π/4 and z = (t − tan c)/(1 + t tan c), |z| ≤ tan(π/16) ≈ 0.199 (neither division
/// can overflow or lose a subnormal argument). The Taylor series of atan z to z²¹ leaves less than
/// z²³/23 < 4·10⁻¹⁸. The octant then comes from the swap and the signs.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let swap = ay > ax;
    let big = if swap { ay } else { ax };
    let small = if swap { ax } else { ay };
    // t = small/big ∈ [0, 1] (0 for (0, 0), as the standard library's atan2(±0, ±0)).
    let t = small / if big > 0.0 { big } else { 1.0 };
    let upper = t > TAN_3PI_16;
    let middle = t > TAN_PI_16;
    let tan_c = if upper {
        1.0
    } else if middle {
        TAN_PI_8
    } else {
        0.0
    };
    let c = if upper {
        FRAC_PI_4
    } else if middle {
        FRAC_PI_8
    } else {
        0.0
    };
    let z = (t - tan_c) / (1.0 + t * tan_c);
    let z2 = z * z;
    let z4 = z2 * z2;
    let z8 = z4 * z4;
    // atan z = z + z³ p(z²), p = −1/3 + z²/5 − z⁴/7 + … + z¹⁸/21, by Estrin's scheme.
    let p01 = (-1.0 / 3.0 + z2 * (1.0 / 5.0)) + z4 * (-1.0 / 7.0 + z2 * (1.0 / 9.0));
    let p23 = (-1.0 / 11.0 + z2 * (1.0 / 13.0)) + z4 * (-1.0 / 15.0 + z2 * (1.0 / 17.0));
    let p4 = -1.0 / 19.0 + z2 * (1.0 / 21.0);
    let p = p01 + z8 * (p23 + z8 * p4);
    let a = c + (z + z * z2 * p);
    let a = if swap { FRAC_PI_2 - a } else { a };
    let a = if x.is_sign_negative() { PI - a } else { a };
    a.copysign(y)
}
