//! The wasm entry: a `WebHandle` that `www/index.html` creates and starts on its canvas, and
//! that the page (and the browser tests) ask for the app's status and for panics.

use crate::app::{AppOptions, RotorLabApp};
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// Handle to the running app, owned by the page's JavaScript.
#[wasm_bindgen]
pub struct WebHandle {
    runner: eframe::WebRunner,
}

#[wasm_bindgen]
impl WebHandle {
    /// Installs the panic handler and the logger; call `start` next.
    #[wasm_bindgen(constructor)]
    pub fn new() -> Self {
        eframe::WebLogger::init(log::LevelFilter::Info).ok();
        Self {
            runner: eframe::WebRunner::new(),
        }
    }

    /// Starts the app on `canvas`, its live runs stepping in `worker` (`www/sim_worker.js`)
    /// when one is given, else in the frame. Rejects when no WebGPU or WebGL2 adapter can be had.
    pub async fn start(
        &self,
        canvas: web_sys::HtmlCanvasElement,
        worker: Option<web_sys::Worker>,
    ) -> Result<(), JsValue> {
        let window = web_sys::window();
        let fragment = window
            .as_ref()
            .and_then(|w| w.location().hash().ok())
            .unwrap_or_default();
        let performance = window.as_ref().and_then(|w| w.performance());
        let options = AppOptions {
            url_fragment: fragment,
            url_sink: Some(Box::new(|fragment: &str| {
                if let Some(history) = web_sys::window().and_then(|w| w.history().ok()) {
                    let url = format!("#{fragment}");
                    let _ = history.replace_state_with_url(&JsValue::NULL, "", Some(&url));
                }
            })),
            clock_ms: Box::new(move || performance.as_ref().map_or(0.0, |p| p.now())),
            save_file: Some(Box::new(download)),
        };
        self.runner
            .start(
                canvas,
                eframe::WebOptions::default(),
                Box::new(move |cc| {
                    if let Some(worker) = worker {
                        let link = crate::remote::WorkerLink::new(worker, cc.egui_ctx.clone());
                        crate::runner::set_link_factory(Some(Box::new(move || {
                            (!link.unavailable())
                                .then(|| Box::new(link.clone()) as Box<dyn crate::stepper::Link>)
                        })));
                    }
                    Ok(Box::new(RotorLabApp::new(cc, options)))
                }),
            )
            .await
    }

    /// Stops the app and frees its resources.
    pub fn destroy(&self) {
        self.runner.destroy();
    }

    /// Whether the app has panicked.
    pub fn has_panicked(&self) -> bool {
        self.runner.has_panicked()
    }

    /// The panic message, if the app has panicked.
    pub fn panic_message(&self) -> Option<String> {
        self.runner.panic_summary().map(|s| s.message())
    }

    /// The app's status as JSON (see `status::PageStatus`).
    pub fn status(&self) -> String {
        crate::status::status_json()
    }

    /// Every preset's golden run computed by this wasm build, compared with the table `golden`
    /// the native tests hold to (`rotorlab::models::golden::compare`, the same rule), as JSON:
    /// `{values, identical, worst, worst_at, failures}`, or `{error}`.
    pub fn golden_report(&self, golden: &str) -> String {
        let report = rotorlab::models::golden::golden_table()
            .and_then(|mine| rotorlab::models::golden::compare(golden, &mine));
        match report {
            Ok(r) => serde_json::json!({
                "values": r.values,
                "identical": r.identical,
                "worst": r.worst.0,
                "worst_at": r.worst.1,
                "failures": r.failures,
            }),
            Err(e) => serde_json::json!({ "error": e }),
        }
        .to_string()
    }
}

/// Offers `bytes` to the user as a download named `name`.
fn download(name: &str, bytes: &[u8]) -> Result<String, String> {
    let fail = |e: JsValue| format!("download of {name} failed: {e:?}");
    let array = js_sys::Uint8Array::from(bytes);
    let parts = js_sys::Array::of1(&array);
    let blob = web_sys::Blob::new_with_u8_array_sequence(&parts).map_err(fail)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob).map_err(fail)?;
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| format!("download of {name} failed: no document"))?;
    let anchor: web_sys::HtmlAnchorElement = document
        .create_element("a")
        .map_err(fail)?
        .dyn_into()
        .map_err(|_| format!("download of {name} failed: no anchor element"))?;
    anchor.set_href(&url);
    anchor.set_download(name);
    anchor.click();
    let _ = web_sys::Url::revoke_object_url(&url);
    Ok(format!("{name} (download)"))
}
