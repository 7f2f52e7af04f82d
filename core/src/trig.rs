//! sin and cos together, the same bits on every target.

/// (sin x, cos x), x in radians, by the `libm` crate's `sincos` (musl's, within an ulp): one
/// argument reduction for both. `f64::sin_cos` calls the C library natively, and in wasm32 it
/// computes sin and cos apart (about 1.8× the time of `sincos` natively); this gives the
/// native run and the page the same numbers, at about the C library's speed natively.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Units in the last place between a and b of the same sign.
    fn ulps(a: f64, b: f64) -> u64 {
        if a.is_sign_negative() != b.is_sign_negative() {
            return u64::MAX;
        }
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    /// Within two ulps of the C library's (each is within one of the exact value), over small
    /// and large angles (a hub's azimuth grows without bound), and exact at 0.
    #[test]
    fn agrees_with_the_c_library() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        for k in -2000..=2000 {
            let x = k as f64 * 0.7391 + 1e-3 * (k as f64).powi(2);
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            assert!(ulps(s, s0) <= 2, "sin {x}: {s} vs {s0}");
            assert!(ulps(c, c0) <= 2, "cos {x}: {c} vs {c0}");
        }
    }
}
