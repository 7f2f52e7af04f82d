//! Export of a plot (or the 3D view) as PNG.
//!
//! The app asks the integration (eframe on the web and natively, egui_kittest in the tests) for a
//! screenshot of the next frame, crops it to the plot's rectangle and encodes it as PNG, with the
//! scenario's link stored in the file as a text chunk so a saved plot says what it shows.

use std::sync::{Arc, Mutex};

/// Frames to wait for the screenshot before giving up (an integration without screenshot
/// support never answers).
const MAX_WAIT_FRAMES: u32 = 120;

/// A screenshot slot filled by the integration's callback.
type Slot = Arc<Mutex<Option<Arc<egui::ColorImage>>>>;

/// What an export captures.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ExportTarget {
    /// The open plot tab.
    Plot,
    /// The 3D view (drawn without its controls while it is captured).
    View,
}

/// One requested export.
struct Pending {
    target: ExportTarget,
    /// File name to save under.
    name: String,
    /// The plot's rectangle, points.
    rect: egui::Rect,
    /// Pixels per point when the request was made.
    pixels_per_point: f32,
    /// Text stored in the PNG (the scenario link).
    source: String,
    slot: Slot,
    frames_waited: u32,
}

/// A finished export: the file name and the PNG bytes, or why it failed.
pub(crate) type Finished = Result<(String, Vec<u8>), String>;

/// An export asked for in this frame, whose screenshot is requested in the next one (so the
/// frame captured is drawn knowing it is captured, e.g. without the 3D view's controls).
struct Deferred {
    target: ExportTarget,
    name: String,
    rect: egui::Rect,
    source: String,
}

/// The export of a plot as PNG, at most one at a time.
#[derive(Default)]
pub(crate) struct PlotExport {
    deferred: Option<Deferred>,
    pending: Option<Pending>,
}

impl PlotExport {
    /// Whether an export is under way.
    pub(crate) fn busy(&self) -> bool {
        self.deferred.is_some() || self.pending.is_some()
    }

    /// Whether an export of `target` is under way: the frames drawn until its screenshot
    /// arrives are the ones captured.
    pub(crate) fn capturing(&self, target: ExportTarget) -> bool {
        self.deferred.as_ref().is_some_and(|d| d.target == target)
            || self.pending.as_ref().is_some_and(|p| p.target == target)
    }

    /// Asks for an export of `rect` (points) as `name` (see [`PlotExport::request`]), with the
    /// screenshot requested at the start of the next frame, which is drawn as captured.
    pub(crate) fn request_next_frame(
        &mut self,
        target: ExportTarget,
        name: String,
        rect: egui::Rect,
        source: String,
    ) {
        self.deferred = Some(Deferred {
            target,
            name,
            rect,
            source,
        });
    }

    /// Requests the screenshot of an export deferred from the last frame (call at the start of
    /// a frame).
    pub(crate) fn begin_frame(&mut self, ctx: &egui::Context) {
        if let Some(d) = self.deferred.take() {
            self.request(ctx, d.target, d.name, d.rect, d.source);
        }
    }

    /// Asks for a screenshot of the next frame, to be cropped to `rect` (points) and saved as
    /// `name`; `source` is stored in the file as its "Source" text.
    pub(crate) fn request(
        &mut self,
        ctx: &egui::Context,
        target: ExportTarget,
        name: String,
        rect: egui::Rect,
        source: String,
    ) {
        let slot: Slot = Arc::default();
        let filled = Arc::clone(&slot);
        let repaint = ctx.clone();
        ctx.request_screenshot(move |image| {
            if let Ok(mut s) = filled.lock() {
                *s = Some(image);
            }
            repaint.request_repaint();
        });
        self.pending = Some(Pending {
            target,
            name,
            rect,
            pixels_per_point: ctx.pixels_per_point(),
            source,
            slot,
            frames_waited: 0,
        });
    }

    /// Called once per frame: returns the export once its screenshot has arrived (or once it
    /// has waited too long).
    pub(crate) fn poll(&mut self) -> Option<Finished> {
        let pending = self.pending.as_mut()?;
        let image = pending.slot.lock().ok().and_then(|mut s| s.take());
        let Some(image) = image else {
            pending.frames_waited += 1;
            if pending.frames_waited > MAX_WAIT_FRAMES {
                self.pending = None;
                return Some(Err(
                    "the plot could not be saved as PNG: this renderer returned no screenshot"
                        .to_owned(),
                ));
            }
            return None;
        };
        let pending = self.pending.take()?;
        let cropped = crop(&image, pending.rect, pending.pixels_per_point)
            .ok_or_else(|| "the plot could not be saved as PNG: it is not on screen".to_owned());
        Some(cropped.and_then(|img| {
            encode_png(&img, &pending.source)
                .map(|bytes| (pending.name, bytes))
                .map_err(|e| format!("the plot could not be saved as PNG: {e}"))
        }))
    }
}

/// The part of `image` under `rect` (points, at `pixels_per_point`), clamped to the image;
/// `None` when nothing of it is inside.
pub(crate) fn crop(
    image: &egui::ColorImage,
    rect: egui::Rect,
    pixels_per_point: f32,
) -> Option<egui::ColorImage> {
    let [w, h] = image.size;
    let px = |v: f32, max: usize| ((v * pixels_per_point).round().max(0.0) as usize).min(max);
    let (x0, x1) = (px(rect.min.x, w), px(rect.max.x, w));
    let (y0, y1) = (px(rect.min.y, h), px(rect.max.y, h));
    (x1 > x0 && y1 > y0).then(|| image.region_by_pixels([x0, y0], [x1 - x0, y1 - y0]))
}

/// Encodes `image` as an 8-bit RGBA PNG with `source` as its "Source" text chunk.
pub(crate) fn encode_png(image: &egui::ColorImage, source: &str) -> Result<Vec<u8>, String> {
    let [w, h] = image.size;
    let (w32, h32) = (
        u32::try_from(w).map_err(|e| e.to_string())?,
        u32::try_from(h).map_err(|e| e.to_string())?,
    );
    let rgba: Vec<u8> = image
        .pixels
        .iter()
        .flat_map(|c| c.to_srgba_unmultiplied())
        .collect();
    let mut bytes = Vec::new();
    let mut encoder = png::Encoder::new(&mut bytes, w32, h32);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    if !source.is_empty() {
        encoder
            .add_text_chunk("Source".to_owned(), source.to_owned())
            .map_err(|e| e.to_string())?;
    }
    let mut writer = encoder.write_header().map_err(|e| e.to_string())?;
    writer.write_image_data(&rgba).map_err(|e| e.to_string())?;
    writer.finish().map_err(|e| e.to_string())?;
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gradient(w: usize, h: usize) -> egui::ColorImage {
        let pixels = (0..w * h)
            .map(|i| egui::Color32::from_rgb((i % w) as u8, (i / w) as u8, 7))
            .collect();
        egui::ColorImage::new([w, h], pixels)
    }

    #[test]
    fn crop_takes_the_rect_in_pixels_and_clamps_it() {
        let img = gradient(100, 50);
        let rect = egui::Rect::from_min_max(egui::pos2(10.0, 5.0), egui::pos2(30.0, 15.0));
        let c = crop(&img, rect, 2.0).expect("inside");
        assert_eq!(c.size, [40, 20]);
        assert_eq!(c.pixels[0], egui::Color32::from_rgb(20, 10, 7));
        let partly = egui::Rect::from_min_max(egui::pos2(90.0, 40.0), egui::pos2(200.0, 90.0));
        assert_eq!(
            crop(&img, partly, 1.0).expect("partly inside").size,
            [10, 10]
        );
        let outside = egui::Rect::from_min_max(egui::pos2(120.0, 0.0), egui::pos2(130.0, 10.0));
        assert!(crop(&img, outside, 1.0).is_none());
    }

    #[test]
    fn png_round_trips_pixels_and_source() {
        let img = gradient(17, 9);
        let bytes = encode_png(&img, "#lesson=spinup").expect("encodes");
        let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
        let mut reader = decoder.read_info().expect("header");
        let info = reader.info();
        assert_eq!((info.width, info.height), (17, 9));
        let text = info
            .uncompressed_latin1_text
            .iter()
            .find(|t| t.keyword == "Source")
            .map(|t| t.text.clone());
        assert_eq!(text.as_deref(), Some("#lesson=spinup"));
        let mut buf = vec![0; reader.output_buffer_size().expect("size")];
        reader.next_frame(&mut buf).expect("pixels");
        let expect: Vec<u8> = img.pixels.iter().flat_map(|c| c.to_array()).collect();
        assert_eq!(buf, expect);
    }
}
