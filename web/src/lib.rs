//! RotorLab in the browser and in a native window: one eframe/egui app ([`RotorLabApp`]) with
//! the lessons, a wgpu 3D view and live plots. The wasm entry (`web_entry`, wasm32 only) and the
//! native entry (`main.rs`) both start the same app; nothing else in this crate branches on the
//! target.

mod app;
mod app_panels;
mod frame_rate;
pub mod helicopter;
mod history;
pub mod lesson;
mod mode_shape;
mod params;
mod plot_export;
pub mod quadrotor;
#[cfg(target_arch = "wasm32")]
mod remote;
pub mod render;
mod runner;
mod session;
pub mod status;
pub mod stepper;
pub mod twin_rotor;
mod url_state;
mod views;
#[cfg(target_arch = "wasm32")]
mod web_entry;
pub mod worksheet;

pub use app::{AppOptions, FileSaver, RotorLabApp, UrlSink};
pub use helicopter::scene::{BLADE_COLORS, HelicopterScene};
pub use runner::{LinkFactory, SimRunner, Speed, set_link_factory};
pub use url_state::UrlState;
