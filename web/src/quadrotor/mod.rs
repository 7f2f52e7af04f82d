//! The multirotor's pack for the page: its 3D scene, its panel parameters with teaching ranges,
//! and its three lessons (listed in [`crate::lesson`]'s packs, so the picker, the link and the
//! tests treat them like any other).

pub mod flight;
pub mod lessons;
pub mod panel;
pub mod scene;

pub use scene::QuadrotorScene;
