//! The live spectrogram of one channel as a GPU texture (one texel per STFT column and bin,
//! re-uploaded only when a column arrives), with the order lines k·Ω(t)/2π drawn over it and a
//! readout of the 1/rev amplitude.

use super::colormap::viridis;
use crate::runner::SimRunner;
use egui_plot::{Legend, Line, Plot, PlotImage, PlotPoint};

/// Highest frequency shown, Hz.
const F_MAX: f64 = 60.0;
/// Colour range below the peak, dB.
const DB_RANGE: f64 = 60.0;

/// The spectrogram view.
pub struct SpectrogramView {
    texture: Option<egui::TextureHandle>,
    revision: u64,
    extent: Option<([f64; 2], [f64; 2])>,
    /// Orders drawn as lines (multiples of the rotor speed).
    pub orders: Vec<u32>,
    /// Amplitude of the 1/rev order in the newest column (signal units), for readouts and tests.
    pub one_per_rev: f64,
    /// Largest 1/rev amplitude seen in this run.
    pub one_per_rev_max: f64,
    peak_db: f64,
}

impl SpectrogramView {
    /// A view with order lines 1/rev and `blades`/rev.
    pub fn new(blades: usize) -> Self {
        let mut orders = vec![1];
        if blades > 1 {
            orders.push(blades as u32);
        }
        Self {
            texture: None,
            revision: u64::MAX,
            extent: None,
            orders,
            one_per_rev: 0.0,
            one_per_rev_max: 0.0,
            peak_db: -200.0,
        }
    }

    /// Forgets the run (after a reset).
    pub fn reset(&mut self) {
        self.revision = u64::MAX;
        self.one_per_rev = 0.0;
        self.one_per_rev_max = 0.0;
        self.peak_db = -200.0;
    }

    /// Re-reads the runner's spectrogram when it has new columns (call once per frame, shown or not).
    pub fn update(&mut self, ctx: &egui::Context, runner: &SimRunner) {
        let Some(live) = runner.spectrogram() else {
            return;
        };
        if live.revision == self.revision {
            return;
        }
        self.revision = live.revision;
        let stream = &live.stream;
        let df = stream.stft().config().sample_rate / stream.stft().config().fft_length as f64;
        let bins = ((F_MAX / df).ceil() as usize + 1).min(stream.stft().config().bins());
        let cols = stream.len();
        if cols == 0 || bins == 0 {
            self.extent = None;
            return;
        }
        // Peak in dB over what is shown, for the colour scale (never shrinks within a run).
        let mut peak = self.peak_db;
        for j in 0..cols {
            if let Some(c) = stream.column(j) {
                for v in &c[..bins] {
                    peak = peak.max(20.0 * v.max(1e-30).log10());
                }
            }
        }
        self.peak_db = peak;
        let mut image = egui::ColorImage::filled([cols, bins], egui::Color32::BLACK);
        for j in 0..cols {
            if let Some(c) = stream.column(j) {
                for (k, v) in c[..bins].iter().enumerate() {
                    let db = 20.0 * v.max(1e-30).log10();
                    let t = 1.0 - (peak - db) / DB_RANGE;
                    // Row 0 is the top of the image: the highest frequency.
                    image.pixels[(bins - 1 - k) * cols + j] = viridis(t);
                }
            }
        }
        let options = egui::TextureOptions::NEAREST;
        match &mut self.texture {
            Some(t) => t.set(image, options),
            None => self.texture = Some(ctx.load_texture("spectrogram", image, options)),
        }
        let t0 = stream.column_time(0).unwrap_or(0.0);
        let t1 = stream.column_time(cols - 1).unwrap_or(t0);
        let hop = stream.stft().config().hop as f64 / stream.stft().config().sample_rate;
        self.extent = Some((
            [t0 - 0.5 * hop, t1 + 0.5 * hop],
            [-0.5 * df, (bins as f64 - 0.5) * df],
        ));

        // 1/rev amplitude: the newest column interpolated at Ω/2π.
        if let Some((_, col)) = stream.latest() {
            let f = runner.rotor_speed() / std::f64::consts::TAU;
            let x = f / df;
            let i = x.floor() as usize;
            if i + 1 < col.len() {
                let a = col[i] + (col[i + 1] - col[i]) * (x - i as f64);
                self.one_per_rev = a;
                self.one_per_rev_max = self.one_per_rev_max.max(a);
            }
        }
    }

    /// Draws the view.
    pub fn ui(&mut self, ui: &mut egui::Ui, runner: &SimRunner) {
        let channel = runner
            .spectrogram()
            .and_then(|l| runner.channel_names().get(l.channel))
            .cloned()
            .unwrap_or_default();
        let unit = runner
            .spectrogram()
            .and_then(|l| runner.channel_units().get(l.channel))
            .copied()
            .unwrap_or("");
        let window = runner.spectrogram().map_or(String::new(), |l| {
            let c = l.stream.stft().config();
            format!(
                "Hann {:.2} s ({} samples at {:.0} Hz)",
                c.length as f64 / c.sample_rate,
                c.length,
                c.sample_rate
            )
        });
        ui.horizontal(|ui| {
            ui.label(format!(
                "Spectrogram of {channel} ({unit}), {window}, colour: dB below the peak (range {DB_RANGE} dB)"
            ));
            ui.separator();
            ui.label(format!("1/rev amplitude now {:.3e} {unit}", self.one_per_rev));
        });
        let history = runner.history();
        let omega = runner.channel_index("omega");
        Plot::new("spectrogram")
            .legend(Legend::default())
            .x_axis_label("time (s)")
            .y_axis_label("frequency (Hz)")
            .include_y(0.0)
            .include_y(F_MAX)
            .show(ui, |plot_ui| {
                if let (Some(texture), Some((tx, fy))) = (&self.texture, self.extent) {
                    plot_ui.image(PlotImage::new(
                        "spectrogram",
                        texture.id(),
                        PlotPoint::new(0.5 * (tx[0] + tx[1]), 0.5 * (fy[0] + fy[1])),
                        egui::vec2((tx[1] - tx[0]) as f32, (fy[1] - fy[0]) as f32),
                    ));
                }
                if let Some(w) = omega {
                    for &k in &self.orders {
                        let pts: Vec<[f64; 2]> = (0..history.len())
                            .filter_map(|i| history.row(i))
                            .map(|r| [r[0], f64::from(k) * r[w] / std::f64::consts::TAU])
                            .filter(|p| p[1] <= F_MAX)
                            .collect();
                        plot_ui.line(
                            Line::new(format!("{k}/rev"), pts)
                                .color(egui::Color32::from_rgba_unmultiplied(255, 255, 255, 150))
                                .style(egui_plot::LineStyle::dashed_loose()),
                        );
                    }
                }
            });
    }
}
