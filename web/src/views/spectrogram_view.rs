//! The live spectrogram of one channel as a GPU texture (one texel per STFT column and bin,
//! re-uploaded only when a column arrives), with the order lines k·Ω(t)/2π drawn over it and a
//! readout of the 1/rev amplitude.

use super::colormap::viridis;
use crate::runner::SimRunner;
use egui_plot::{Legend, Line, Plot, PlotImage, PlotPoint, Text};

/// Highest frequency the view shows at most, Hz (the live spectrogram's Nyquist frequency).
const F_CEILING: f64 = 100.0;
/// Lowest top of the frequency axis, Hz.
const F_FLOOR: f64 = 2.0;

/// The top of the frequency axis for a rotor of `blades` blades turning at most at `omega_top`
/// (rad/s): 15 % above the (N+1)/rev line at that speed, so that the 1/rev and N/rev lines and
/// what lies between them fill the plot (everything a lesson is about is below it), within
/// [`F_FLOOR`, `F_CEILING`] Hz.
pub fn frequency_top(blades: usize, omega_top: f64) -> f64 {
    let f = (blades as f64 + 1.0) * omega_top.abs() / std::f64::consts::TAU * 1.15;
    if f.is_finite() {
        f.clamp(F_FLOOR, F_CEILING)
    } else {
        F_CEILING
    }
}

/// The colour of the k/rev order line: 1/rev orange, the blade-passage order cyan, others pink.
fn order_color(k: u32, blades: u32) -> egui::Color32 {
    match k {
        1 => egui::Color32::from_rgb(255, 170, 60),
        k if k == blades => egui::Color32::from_rgb(90, 220, 255),
        _ => egui::Color32::from_rgb(255, 120, 200),
    }
}
/// Colour range below the top of the scale, dB.
const DB_RANGE: f64 = 60.0;

/// What the top colour of the spectrogram means.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ColourScale {
    /// The run's own peak (a weak and a strong run look alike: for seeing what is there).
    BelowPeak,
    /// A fixed level, dB re 1 unit of the channel (amplitude: a sinusoid of amplitude A reads
    /// 20·log10(A)): runs can be compared colour for colour.
    Absolute {
        /// The level of the top colour, dB re 1 unit.
        top_db: f32,
    },
}

impl ColourScale {
    /// The level of the top colour, dB, for a run whose peak is `peak_db`.
    fn top(self, peak_db: f32) -> f32 {
        match self {
            ColourScale::BelowPeak => peak_db,
            ColourScale::Absolute { top_db } => top_db,
        }
    }

    /// Where a level of `db` lies on the colour bar, 0 (bottom) to 1 (top), clamped by the
    /// palette.
    fn fraction(self, db: f32, peak_db: f32) -> f32 {
        1.0 - (self.top(peak_db) - db) / DB_RANGE as f32
    }
}

/// An absolute scale whose top is the first multiple of 10 dB at or above `peak_db`: switching
/// to it keeps the picture, and then holds it for the runs that follow.
fn absolute_above(peak_db: f32) -> ColourScale {
    let top = if peak_db.is_finite() && peak_db > -590.0 {
        (peak_db / 10.0).ceil() * 10.0
    } else {
        0.0
    };
    ColourScale::Absolute { top_db: top }
}
/// Most points an order line is drawn with.
const ORDER_LINE_POINTS: usize = 600;

/// The spectrogram view.
pub struct SpectrogramView {
    texture: Option<egui::TextureHandle>,
    revision: u64,
    extent: Option<([f64; 2], [f64; 2])>,
    /// Orders drawn as lines (multiples of the rotor speed).
    pub orders: Vec<u32>,
    /// Blade count (the N of the N/rev line).
    blades: u32,
    /// Top of the frequency axis, Hz (see [`frequency_top`]).
    pub f_max: f64,
    /// Amplitude of the 1/rev order in the newest column (signal units), for readouts and tests.
    pub one_per_rev: f64,
    /// Largest 1/rev amplitude seen in this run.
    pub one_per_rev_max: f64,
    /// The held columns in dB, converted once each.
    levels: ColumnLevels,
    palette: Palette,
    /// What the top colour means (kept through resets, so runs compare).
    pub scale: ColourScale,
    /// An earlier run's spectrogram pinned for comparison, drawn below on the same colours.
    reference: Option<PinnedSpectrogram>,
}

/// A pinned run's spectrogram: its levels and extent as they were, recoloured when the scale
/// changes.
struct PinnedSpectrogram {
    label: String,
    levels: ColumnLevels,
    extent: ([f64; 2], [f64; 2]),
    texture: Option<egui::TextureHandle>,
    /// The scale its texture was drawn with.
    drawn_with: Option<ColourScale>,
}

/// The spectrogram's held columns in dB (oldest first), each converted from magnitude once,
/// when it arrives: a frame that brings one new column converts one column, not all 1200.
#[derive(Clone, Default)]
struct ColumnLevels {
    /// Bins per column.
    bins: usize,
    /// `len × bins` levels, dB, column after column.
    db: Vec<f32>,
    /// Columns held.
    len: usize,
    /// The stream's column count when last read.
    seen_total: u64,
    /// Largest level converted in this stream epoch, dB (the colour scale's top).
    peak_db: f32,
    /// The stream's epoch when last read (a new stream or a reset changes it).
    epoch: u64,
}

impl ColumnLevels {
    /// Brings the levels up to date with `stream` of `epoch`, keeping the lowest `bins` bins.
    fn update(&mut self, stream: &rotorlab::signal::StreamingSpectrogram, epoch: u64, bins: usize) {
        let total = stream.total_columns();
        let held = stream.len();
        let fresh = total.saturating_sub(self.seen_total) as usize;
        let continued = epoch == self.epoch
            && total >= self.seen_total
            && fresh < held
            && self.len + fresh >= held;
        if bins != self.bins || !continued {
            // A reset, a new stream or more new columns than are held: convert them all.
            self.bins = bins;
            self.len = 0;
            self.db.clear();
            self.peak_db = -600.0;
            self.append(stream, 0..held);
        } else {
            // Drop the oldest columns the ring buffer overwrote, then add the new ones.
            let dropped = self.len + fresh - held;
            self.db.drain(..dropped * bins);
            self.len -= dropped;
            self.append(stream, held - fresh..held);
        }
        self.seen_total = total;
        self.epoch = epoch;
    }

    fn append(
        &mut self,
        stream: &rotorlab::signal::StreamingSpectrogram,
        range: std::ops::Range<usize>,
    ) {
        for j in range {
            if let Some(c) = stream.column(j) {
                for v in &c[..self.bins] {
                    let db = (20.0 * v.max(1e-30).log10()) as f32;
                    self.peak_db = self.peak_db.max(db);
                    self.db.push(db);
                }
                self.len += 1;
            }
        }
    }

    /// Column `j` (0 the oldest) in dB.
    fn column(&self, j: usize) -> &[f32] {
        self.db
            .get(j * self.bins..(j + 1) * self.bins)
            .unwrap_or(&[])
    }
}

/// The picture of `levels` on colour scale `scale` (below their own peak, or absolute): one
/// texel per column and bin, the highest frequency on top.
fn picture(levels: &ColumnLevels, scale: ColourScale, palette: &Palette) -> egui::ColorImage {
    let (cols, bins) = (levels.len, levels.bins);
    let mut image = egui::ColorImage::filled([cols, bins], egui::Color32::BLACK);
    for j in 0..cols {
        for (k, &db) in levels.column(j).iter().enumerate() {
            let t = scale.fraction(db, levels.peak_db);
            // Row 0 is the top of the image: the highest frequency.
            image.pixels[(bins - 1 - k) * cols + j] = palette.color(t);
        }
    }
    image
}

/// Writes `image` into the texture in `slot` (made on first use, named `name`), texel for texel.
fn upload(
    slot: &mut Option<egui::TextureHandle>,
    ctx: &egui::Context,
    name: &str,
    image: egui::ColorImage,
) {
    let options = egui::TextureOptions::NEAREST;
    match slot {
        Some(t) => t.set(image, options),
        None => *slot = Some(ctx.load_texture(name, image, options)),
    }
}

/// The spectrogram `texture` spread over `extent` ([t0, t1] s, [f0, f1] Hz) of a plot; unnamed,
/// so a legend lists only the order lines.
fn image_over(
    texture: &egui::TextureHandle,
    ([t0, t1], [f0, f1]): ([f64; 2], [f64; 2]),
) -> PlotImage {
    PlotImage::new(
        "",
        texture.id(),
        PlotPoint::new(0.5 * (t0 + t1), 0.5 * (f0 + f1)),
        egui::vec2((t1 - t0) as f32, (f1 - f0) as f32),
    )
}

/// Viridis sampled at 256 levels, so a texel costs a table look-up.
struct Palette([egui::Color32; 256]);

impl Default for Palette {
    fn default() -> Self {
        Self(std::array::from_fn(|i| viridis(i as f64 / 255.0)))
    }
}

impl Palette {
    /// The colour of `t` in [0, 1] (clamped; NaN is the bottom colour).
    fn color(&self, t: f32) -> egui::Color32 {
        let i = (t * 255.0).round();
        self.0[if i >= 0.0 { (i as usize).min(255) } else { 0 }]
    }
}

impl SpectrogramView {
    /// A view with order lines 1/rev and `blades`/rev, its frequency axis fitted to a rotor
    /// turning at most at `omega_top` rad/s.
    pub fn new(blades: usize, omega_top: f64) -> Self {
        let mut orders = vec![1];
        if blades > 1 {
            orders.push(blades as u32);
        }
        Self {
            texture: None,
            revision: u64::MAX,
            extent: None,
            orders,
            blades: blades as u32,
            f_max: frequency_top(blades, omega_top),
            one_per_rev: 0.0,
            one_per_rev_max: 0.0,
            levels: ColumnLevels::default(),
            palette: Palette::default(),
            scale: ColourScale::BelowPeak,
            reference: None,
        }
    }

    /// Fits the frequency axis to a top rotor speed `omega_top` (rad/s), e.g. after the student
    /// raised the set speed; the picture is rebuilt when the range changes.
    pub fn set_top_speed(&mut self, omega_top: f64) {
        let f = frequency_top(self.blades as usize, omega_top);
        if f != self.f_max {
            self.f_max = f;
            self.revision = u64::MAX;
            self.levels = ColumnLevels::default();
        }
    }

    /// Forgets the run (after a reset).
    pub fn reset(&mut self) {
        self.revision = u64::MAX;
        self.one_per_rev = 0.0;
        self.one_per_rev_max = 0.0;
        self.levels = ColumnLevels::default();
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
        let bins = ((self.f_max / df).ceil() as usize + 1).min(stream.stft().config().bins());
        let cols = stream.len();
        if cols == 0 || bins == 0 {
            self.extent = None;
            return;
        }
        self.levels.update(stream, live.epoch, bins);
        let image = picture(&self.levels, self.scale, &self.palette);
        upload(&mut self.texture, ctx, "spectrogram", image);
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

    /// Pins the run shown now for comparison, as `label`; the colour scale becomes absolute (if
    /// it was relative to each run's peak, the two pictures would not compare). Nothing to pin
    /// before the first column.
    pub fn pin(&mut self, label: String) {
        let Some(extent) = self.extent.filter(|_| self.levels.len > 0) else {
            return;
        };
        if self.scale == ColourScale::BelowPeak {
            self.scale = absolute_above(self.levels.peak_db);
            self.revision = u64::MAX;
        }
        self.reference = Some(PinnedSpectrogram {
            label,
            levels: self.levels.clone(),
            extent,
            texture: None,
            drawn_with: None,
        });
    }

    /// Takes over what the student set on `old` (the colour scale, the pinned run): the view of
    /// another preset of the same lesson.
    pub fn keep_from(&mut self, old: SpectrogramView) {
        self.scale = old.scale;
        self.reference = old.reference;
    }

    /// Forgets the pinned run.
    pub fn unpin(&mut self) {
        self.reference = None;
    }

    /// The colour scale: below the run's peak, or absolute in dB re 1 unit with its top level.
    fn scale_picker(&mut self, ui: &mut egui::Ui, unit: &str) {
        let unit = if unit.is_empty() { "unit" } else { unit };
        let before = self.scale;
        let absolute = matches!(self.scale, ColourScale::Absolute { .. });
        let name = |abs: bool| {
            if abs {
                format!("dB re 1 {unit}")
            } else {
                "dB below the run's peak".to_owned()
            }
        };
        egui::ComboBox::from_label("colour")
            .selected_text(name(absolute))
            .show_ui(ui, |ui| {
                if ui.selectable_label(!absolute, name(false)).clicked() {
                    self.scale = ColourScale::BelowPeak;
                }
                if ui.selectable_label(absolute, name(true)).clicked() && !absolute {
                    self.scale = absolute_above(self.levels.peak_db);
                }
            })
            .response
            .on_hover_text(
                "Below the peak: every run fills the colour bar. Absolute: the same colour is the \
                 same amplitude in every run (a sinusoid of amplitude A is 20·log10(A) dB), so \
                 two runs compare",
            );
        match &mut self.scale {
            ColourScale::BelowPeak => {
                ui.label(format!("({DB_RANGE} dB range)"));
            }
            ColourScale::Absolute { top_db } => {
                ui.label("top");
                ui.add(
                    egui::DragValue::new(top_db)
                        .range(-300.0..=300.0)
                        .speed(1.0)
                        .suffix(" dB"),
                )
                .on_hover_text("The level of the top colour, dB re 1 unit of the channel");
                ui.label(format!("(to {:.0} dB)", *top_db - DB_RANGE as f32));
            }
        }
        if self.scale != before {
            // Recolour the held columns on the next update.
            self.revision = u64::MAX;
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
            let mean = if c.detrend == rotorlab::signal::Detrend::Mean {
                ", mean removed"
            } else {
                ""
            };
            format!(
                "Hann {:.2} s ({} samples at {:.0} Hz{mean})",
                c.length as f64 / c.sample_rate,
                c.length,
                c.sample_rate
            )
        });
        ui.horizontal_wrapped(|ui| {
            ui.label(format!("Spectrogram of {channel} ({unit}), {window}"));
            ui.separator();
            self.scale_picker(ui, unit);
            ui.separator();
            ui.label(format!(
                "1/rev amplitude now {:.3e} {unit}",
                self.one_per_rev
            ));
        });
        let history = runner.history();
        let omega = runner.channel_index("omega");
        // With a pinned run, it is drawn below on the same colours and time axis.
        if let Some(r) = self.reference.as_mut()
            && r.drawn_with != Some(self.scale)
        {
            let image = picture(&r.levels, self.scale, &self.palette);
            upload(&mut r.texture, ui.ctx(), "spectrogram_pinned", image);
            r.drawn_with = Some(self.scale);
        }
        let link = ui.make_persistent_id("spectrogram_time");
        let live_height = if self.reference.is_some() {
            0.5 * ui.available_height() - 14.0
        } else {
            ui.available_height()
        };
        Plot::new("spectrogram")
            .height(live_height.max(80.0))
            .link_axis(link, [true, true])
            .legend(Legend::default())
            .x_axis_label("time (s)")
            .y_axis_label("frequency (Hz)")
            .include_y(0.0)
            .include_y(self.f_max)
            .show(ui, |plot_ui| {
                if let (Some(texture), Some(extent)) = (&self.texture, self.extent) {
                    plot_ui.image(image_over(texture, extent));
                }
                if let Some(w) = omega {
                    // Ω(t) is smooth on the plot's scale: at most ORDER_LINE_POINTS points (and
                    // the newest row) draw it as well as all 12 000 rows would, far cheaper.
                    let n = history.len();
                    let stride = n.div_ceil(ORDER_LINE_POINTS).max(1);
                    let rows: Vec<usize> = (0..n)
                        .step_by(stride)
                        .chain((n > 0 && !(n - 1).is_multiple_of(stride)).then(|| n - 1))
                        .collect();
                    for &k in &self.orders {
                        let pts: Vec<[f64; 2]> = rows
                            .iter()
                            .filter_map(|&i| history.row(i))
                            .map(|r| [r[0], f64::from(k) * r[w] / std::f64::consts::TAU])
                            .filter(|p| p[1] <= self.f_max)
                            .collect();
                        let colour = order_color(k, self.blades);
                        let name = format!("{k}/rev");
                        // Each line labelled on the line, at its newest point.
                        if let Some(end) = pts.last() {
                            plot_ui.text(
                                Text::new(
                                    "",
                                    PlotPoint::new(end[0], end[1]),
                                    egui::RichText::new(format!("{name} "))
                                        .color(colour)
                                        .strong(),
                                )
                                .anchor(egui::Align2::RIGHT_BOTTOM),
                            );
                        }
                        plot_ui.line(
                            Line::new(name, pts)
                                .color(colour)
                                .width(1.5)
                                .style(egui_plot::LineStyle::dashed_loose()),
                        );
                    }
                }
            });
        if let Some(r) = &self.reference {
            ui.label(
                egui::RichText::new(format!("Pinned run: {} (same colours)", r.label)).small(),
            );
            Plot::new("spectrogram_pinned")
                .link_axis(link, [true, true])
                .x_axis_label("time (s)")
                .y_axis_label("frequency (Hz)")
                .include_y(0.0)
                .include_y(self.f_max)
                .show(ui, |plot_ui| {
                    if let Some(texture) = &r.texture {
                        plot_ui.image(image_over(texture, r.extent));
                    }
                });
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rotorlab::signal::{Scaling, StftConfig, StreamingSpectrogram, Window};

    /// Every held column converted afresh: what the cache must equal.
    fn all_levels(stream: &StreamingSpectrogram, bins: usize) -> Vec<f32> {
        (0..stream.len())
            .flat_map(|j| {
                let c = stream.column(j).expect("held column");
                c[..bins]
                    .iter()
                    .map(|v| (20.0 * v.max(1e-30).log10()) as f32)
                    .collect::<Vec<_>>()
            })
            .collect()
    }

    #[test]
    fn cached_levels_follow_the_ring_buffer_and_resets() {
        let config = StftConfig::new(Window::Hann, 32, 100.0)
            .with_hop(4)
            .with_scaling(Scaling::Magnitude);
        let mut stream = StreamingSpectrogram::new(config, 6, 0.0).expect("stream");
        let mut levels = ColumnLevels::default();
        let bins = 10;
        let signal = |n: usize| (0.3 * n as f64).sin() * (1.0 + 0.01 * n as f64);
        let mut n = 0;
        let epoch = 7;
        // Batches bringing 0 to 9 new columns: growing, then wrapping the 6-column ring.
        for batch in [0, 4, 12, 20, 4, 8, 36, 4, 4, 28, 0] {
            for _ in 0..batch {
                stream.push_sample(signal(n)).expect("finite");
                n += 1;
            }
            levels.update(&stream, epoch, bins);
            assert_eq!(levels.len, stream.len());
            assert_eq!(levels.db, all_levels(&stream, bins), "after sample {n}");
        }
        let peak = all_levels(&stream, bins)
            .into_iter()
            .fold(f32::MIN, f32::max);
        assert!(levels.peak_db >= peak);
        // A reset stream (a new epoch) is read afresh, even with as many columns as before.
        stream.reset(0.0).expect("reset");
        for i in 0..n {
            stream.push_sample(2.0 * signal(i + 5)).expect("finite");
        }
        levels.update(&stream, epoch + 1, bins);
        assert_eq!(levels.db, all_levels(&stream, bins));
    }

    /// Below the peak, a run ten times stronger looks the same; on an absolute scale it sits
    /// 20·log10(10) = 20 dB, a third of the 60 dB bar, higher.
    #[test]
    fn an_absolute_scale_compares_runs_and_a_relative_one_does_not() {
        let weak = 20.0 * 0.01_f32.log10();
        let strong = 20.0 * 0.1_f32.log10();
        let rel = ColourScale::BelowPeak;
        assert!((rel.fraction(weak, weak) - 1.0).abs() < 1e-6);
        assert!((rel.fraction(strong, strong) - 1.0).abs() < 1e-6);
        let abs = ColourScale::Absolute { top_db: 0.0 };
        let (fw, fs) = (abs.fraction(weak, weak), abs.fraction(strong, strong));
        assert!((fw - (1.0 - 40.0 / 60.0)).abs() < 1e-6, "{fw}");
        assert!((fs - fw - 20.0 / 60.0).abs() < 1e-6, "{fs} {fw}");
        // Switching keeps the top at or just above the peak, on a 10 dB step.
        assert_eq!(
            absolute_above(-23.4),
            ColourScale::Absolute { top_db: -20.0 }
        );
        assert_eq!(
            absolute_above(-600.0),
            ColourScale::Absolute { top_db: 0.0 }
        );
        assert_eq!(
            absolute_above(f32::NAN),
            ColourScale::Absolute { top_db: 0.0 }
        );
    }

    #[test]
    fn palette_ends_match_viridis() {
        let p = Palette::default();
        assert_eq!(p.color(0.0), viridis(0.0));
        assert_eq!(p.color(1.0), viridis(1.0));
        assert_eq!(p.color(-2.0), viridis(0.0));
        assert_eq!(p.color(7.0), viridis(1.0));
        assert_eq!(p.color(f32::NAN), viridis(0.0));
    }
}

#[cfg(test)]
mod range_tests {
    use super::*;

    /// The axis ends 15 % above (N+1)/rev at the top speed: the seed rotor (N = 4, 44.4 rad/s)
    /// gives 5 × 44.4 / 2π × 1.15 ≈ 40.6 Hz; Hammond's (N = 4, 21 rad/s) 19.2 Hz.
    #[test]
    fn the_frequency_axis_fits_the_rotor() {
        let tau = std::f64::consts::TAU;
        assert!((frequency_top(4, 44.4) - 5.0 * 44.4 / tau * 1.15).abs() < 1e-12);
        assert!((frequency_top(4, 21.0) - 5.0 * 21.0 / tau * 1.15).abs() < 1e-12);
        assert_eq!(frequency_top(4, 0.0), F_FLOOR);
        assert_eq!(frequency_top(4, 1e6), F_CEILING);
        assert_eq!(frequency_top(4, f64::NAN), F_CEILING);
    }
}
