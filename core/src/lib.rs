//! RotorLab core: the physics and analysis behind the rotorcraft-dynamics teaching simulator.
//!
//! Everything here is plain Rust with no I/O and no rendering, so the same code runs natively
//! (tests, benchmarks, the `rotorlab` CLI) and in the browser (wasm32); the sweeps spread their
//! points over the cores natively and run on the calling thread in wasm.
//! SI units throughout; angles in radians.
//!
//! | module | job |
//! |---|---|
//! | [`spatial`] | 6-D spatial algebra: motion and force vectors, Plücker transforms, inertias |
//! | [`multibody`] | body tree, joints, articulated-body forward dynamics, Newton–Euler loads, sensors |
//! | [`integrate`] | the [`integrate::System`] trait, fixed-step RK4 and adaptive Dormand–Prince 5(4) |
//! | [`control`] | PID controllers and speed ramps |
//! | [`aero`] | airfoils over the whole circle, blade-element section loads, momentum inflow |
//! | [`models`] | rotorcraft models built from scenarios |
//! | [`analysis`] | linearization, modes, root locus, multi-blade coordinates, Floquet |
//! | [`signal`] | windows, STFT, streaming spectrogram, order analysis |
//! | [`scenario`] | the serde scenario schema, validation and the embedded presets |
//! | [`trig`] | sin and cos together, the same on every target |

pub mod aero;
pub mod analysis;
pub mod control;
pub mod integrate;
pub mod models;
pub mod multibody;
pub mod scenario;
pub mod signal;
pub mod spatial;
pub mod trig;
