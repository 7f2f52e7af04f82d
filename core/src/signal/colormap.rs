//! The colour map of spectrograms, one for the CLI's PNG and the page: viridis (matplotlib's
//! perceptually uniform map), sampled at 9 anchors (0, 1/8, …, 1) and interpolated linearly in
//! sRGB. Pure data: the front ends turn the sRGB triple into their own colour type.

/// Viridis at 0, 1/8, …, 1, sRGB.
const VIRIDIS: [[u8; 3]; 9] = [
    [68, 1, 84],
    [71, 44, 122],
    [59, 81, 139],
    [44, 113, 142],
    [33, 144, 141],
    [39, 173, 129],
    [92, 200, 99],
    [170, 220, 50],
    [253, 231, 37],
];

/// The sRGB colour of `t` in [0, 1] (clamped; NaN reads as 0).
pub fn viridis(t: f64) -> [u8; 3] {
    let t = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let x = t * (VIRIDIS.len() - 1) as f64;
    let i = (x.floor() as usize).min(VIRIDIS.len() - 2);
    let f = x - i as f64;
    let mix = |a: u8, b: u8| (f64::from(a) + (f64::from(b) - f64::from(a)) * f).round() as u8;
    let (a, b) = (VIRIDIS[i], VIRIDIS[i + 1]);
    [mix(a[0], b[0]), mix(a[1], b[1]), mix(a[2], b[2])]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_anchors_and_clamping() {
        assert_eq!(viridis(0.0), [68, 1, 84]);
        assert_eq!(viridis(1.0), [253, 231, 37]);
        assert_eq!(viridis(0.5), [33, 144, 141]);
        assert_eq!(viridis(-3.0), viridis(0.0));
        assert_eq!(viridis(f64::NAN), viridis(0.0));
        // Halfway between two anchors is their mean.
        assert_eq!(viridis(1.0 / 16.0), [70, 23, 103]);
    }

    #[test]
    fn lightness_grows_monotonically() {
        // Viridis is built so that lightness rises from end to end; the green channel here.
        let mut last = 0u8;
        for k in 0..=256 {
            let g = viridis(f64::from(k) / 256.0)[1];
            assert!(g >= last, "at {k}");
            last = g;
        }
    }
}
