//! The page's live simulation in a Web Worker (wasm32 only): `www/sim_worker.js` loads this same
//! wasm and runs a [`WorkerStepper`]; the page talks to it through a [`WorkerLink`]. Commands go
//! as JSON text; a batch comes back as an object of its JSON summary (`meta`) and three
//! `Float64Array`s (`rows`, `tips`, `state`) whose buffers are transferred, not copied. A failure
//! on the worker's side (an error or a panic) comes back as `{error}` and stops the run with
//! that message; a worker whose code did not load says `{unavailable}` (or fires its `error`
//! event before any batch), and the page then steps its runs itself.

use crate::stepper::{Batch, Command, Link, LinkError, Stepper};
use std::cell::{Cell, RefCell};
use std::collections::VecDeque;
use std::rc::Rc;
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::*;

/// The worker's side, exported to `sim_worker.js`.
#[wasm_bindgen]
pub struct WorkerStepper {
    inner: Stepper,
}

/// The message of the last panic on this thread (the worker's), for `sim_worker.js` to report.
static LAST_PANIC: std::sync::Mutex<Option<String>> = std::sync::Mutex::new(None);

#[wasm_bindgen]
impl WorkerStepper {
    /// A stepper with no run yet; keeps the message of a panic for [`worker_panic_message`].
    #[wasm_bindgen(constructor)]
    pub fn new() -> Self {
        std::panic::set_hook(Box::new(|info| {
            if let Ok(mut slot) = LAST_PANIC.lock() {
                *slot = Some(info.to_string());
            }
        }));
        Self {
            inner: Stepper::default(),
        }
    }

    /// Applies one command (JSON text of a [`Command`]).
    pub fn command(&mut self, json: &str) -> Result<(), JsValue> {
        let command: Command = serde_json::from_str(json)
            .map_err(|e| JsValue::from_str(&format!("a bad command for the simulation: {e}")))?;
        self.inner
            .handle(command)
            .map_err(|e| JsValue::from_str(&e))
    }

    /// Whether steps are owed (the worker keeps running while they are).
    pub fn busy(&self) -> bool {
        self.inner.busy()
    }

    /// Steps for at most `budget_ms` and returns the batch as `{meta, rows, tips, state}`, or
    /// null when nothing happened.
    pub fn run(&mut self, budget_ms: f64) -> JsValue {
        let clock = now_ms;
        let Some(mut batch) = self.inner.run(budget_ms, &clock) else {
            return JsValue::NULL;
        };
        let rows = js_sys::Float64Array::from(&batch.rows[..]);
        let tips = js_sys::Float64Array::from(&batch.tips[..]);
        let state = js_sys::Float64Array::from(&batch.state[..]);
        batch.rows = Vec::new();
        batch.tips = Vec::new();
        batch.state = Vec::new();
        let out = js_sys::Object::new();
        let meta = serde_json::to_string(&batch).unwrap_or_default();
        let _ = js_sys::Reflect::set(&out, &"meta".into(), &meta.into());
        let _ = js_sys::Reflect::set(&out, &"rows".into(), &rows);
        let _ = js_sys::Reflect::set(&out, &"tips".into(), &tips);
        let _ = js_sys::Reflect::set(&out, &"state".into(), &state);
        out.into()
    }
}

impl Default for WorkerStepper {
    fn default() -> Self {
        Self::new()
    }
}

/// The worker's clock, ms: `performance.now()` of its global scope (finer than `Date.now()`'s
/// whole milliseconds for an 8 ms slice), else `Date.now()`.
fn now_ms() -> f64 {
    let global = js_sys::global();
    js_sys::Reflect::get(&global, &"performance".into())
        .ok()
        .and_then(|p| {
            let now = js_sys::Reflect::get(&p, &"now".into()).ok()?;
            let now: js_sys::Function = now.dyn_into().ok()?;
            now.call0(&p).ok()?.as_f64()
        })
        .unwrap_or_else(js_sys::Date::now)
}

/// The message of a panic in the worker, if one happened.
#[wasm_bindgen]
pub fn worker_panic_message() -> Option<String> {
    LAST_PANIC.lock().ok().and_then(|slot| slot.clone())
}

/// A message of the worker as it arrived (read into the page's memory when it is taken), or the
/// worker's error event in words.
enum Arrived {
    Message(JsValue),
    Error(LinkError),
}

/// What the page's side of the worker shares with its message handler.
struct Shared {
    worker: web_sys::Worker,
    inbox: RefCell<VecDeque<Arrived>>,
    /// The worker could not start, or failed: new runs step in the page.
    unavailable: Cell<bool>,
    /// A batch has arrived (the worker runs).
    running: Cell<bool>,
}

/// The page's link to the simulation worker; clones share the one worker.
#[derive(Clone)]
pub struct WorkerLink {
    shared: Rc<Shared>,
}

impl WorkerLink {
    /// Listens to `worker`, asking `ctx` for a frame whenever a batch arrives (a paused page
    /// draws a granted single step).
    pub fn new(worker: web_sys::Worker, ctx: egui::Context) -> Self {
        let shared = Rc::new(Shared {
            worker,
            inbox: RefCell::new(VecDeque::new()),
            unavailable: Cell::new(false),
            running: Cell::new(false),
        });
        let weak = Rc::downgrade(&shared);
        let repaint = ctx.clone();
        let on_message = Closure::<dyn FnMut(web_sys::MessageEvent)>::new(
            move |event: web_sys::MessageEvent| {
                if let Some(shared) = weak.upgrade() {
                    shared
                        .inbox
                        .borrow_mut()
                        .push_back(Arrived::Message(event.data()));
                    repaint.request_repaint();
                }
            },
        );
        let weak = Rc::downgrade(&shared);
        // The worker's script did not load or threw outside a command (no message of its own).
        let on_error = Closure::<dyn FnMut(web_sys::Event)>::new(move |event: web_sys::Event| {
            if let Some(shared) = weak.upgrade() {
                // A script that did not load fires a plain Event, an uncaught error an
                // ErrorEvent with its message.
                let what = match event.dyn_ref::<web_sys::ErrorEvent>() {
                    Some(e) => format!("the simulation worker failed: {}", e.message()),
                    None => "the simulation worker's script did not load".to_owned(),
                };
                let error = if shared.running.get() {
                    LinkError::Failed(format!(
                        "The simulation stopped with an internal error: {what}"
                    ))
                } else {
                    LinkError::Unavailable(what)
                };
                shared.inbox.borrow_mut().push_back(Arrived::Error(error));
                ctx.request_repaint();
            }
        });
        shared
            .worker
            .set_onmessage(Some(on_message.as_ref().unchecked_ref()));
        shared
            .worker
            .set_onerror(Some(on_error.as_ref().unchecked_ref()));
        // The handlers live as long as the page.
        on_message.forget();
        on_error.forget();
        Self { shared }
    }

    /// Whether the worker could not start or has failed (new runs then step in the page).
    pub fn unavailable(&self) -> bool {
        self.shared.unavailable.get()
    }
}

impl Shared {
    /// The oldest arrival as a batch or an error, noting whether the worker runs or is gone.
    fn take(&self) -> Option<Result<Batch, LinkError>> {
        let item = match self.inbox.borrow_mut().pop_front()? {
            Arrived::Message(data) => decode(&data),
            Arrived::Error(e) => Err(e),
        };
        match &item {
            Ok(_) => self.running.set(true),
            Err(_) => self.unavailable.set(true),
        }
        Some(item)
    }
}

/// A worker message as a batch, or the worker's error.
fn decode(data: &JsValue) -> Result<Batch, LinkError> {
    let get = |key: &str| js_sys::Reflect::get(data, &key.into()).unwrap_or(JsValue::UNDEFINED);
    if let Some(why) = get("unavailable").as_string() {
        return Err(LinkError::Unavailable(why));
    }
    if let Some(error) = get("error").as_string() {
        return Err(LinkError::Failed(error));
    }
    let bad = |what: String| LinkError::Failed(format!("The simulation stopped: {what}"));
    let meta = get("meta")
        .as_string()
        .ok_or_else(|| bad("its worker sent a message without a batch".to_owned()))?;
    let mut batch: Batch = serde_json::from_str(&meta)
        .map_err(|e| bad(format!("its worker sent a bad batch ({e})")))?;
    let floats = |key: &str| {
        get(key)
            .dyn_into::<js_sys::Float64Array>()
            .map(|a| a.to_vec())
            .unwrap_or_default()
    };
    batch.rows = floats("rows");
    batch.tips = floats("tips");
    batch.state = floats("state");
    Ok(batch)
}

impl Link for WorkerLink {
    fn send(&mut self, command: Command) {
        if let Ok(json) = serde_json::to_string(&command) {
            let _ = self.shared.worker.post_message(&JsValue::from_str(&json));
        }
    }

    fn receive(&mut self) -> Box<dyn Iterator<Item = Result<Batch, LinkError>> + '_> {
        let shared = &self.shared;
        Box::new(std::iter::from_fn(move || shared.take()))
    }
}
