//! The spectrogram colour map of the core ([`rotorlab::signal::colormap`]), as egui colours.

/// The colour of `t` in [0, 1] (clamped): the core's viridis, the same as the CLI's PNG.
pub fn viridis(t: f64) -> egui::Color32 {
    let [r, g, b] = rotorlab::signal::colormap::viridis(t);
    egui::Color32::from_rgb(r, g, b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ends_and_clamping() {
        assert_eq!(viridis(0.0), egui::Color32::from_rgb(68, 1, 84));
        assert_eq!(viridis(1.0), egui::Color32::from_rgb(253, 231, 37));
        assert_eq!(viridis(-3.0), viridis(0.0));
        assert_eq!(viridis(f64::NAN), viridis(0.0));
    }
}
