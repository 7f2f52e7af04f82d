//! What one frame of the 3D view shows: a camera and a list of solid instances.

use super::OrbitCamera;
use bytemuck::{Pod, Zeroable};
use glam::Mat4;

/// Which unit mesh an instance uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// The unit cube [−½, ½]³.
    Cube,
    /// The unit cylinder (radius ½, height 1, axis z).
    Cylinder,
}

/// One solid: a unit mesh placed by `model` (world from mesh, m) with a colour (linear RGB 0..1).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Instance {
    /// Unit mesh.
    pub shape: Shape,
    /// World-from-mesh transform (rotation, non-uniform scale, translation in m).
    pub model: Mat4,
    /// Linear RGB colour, 0..1.
    pub color: [f32; 3],
}

impl Instance {
    /// A unit `shape` scaled to `size` (m), turned by `rot` and centred at `center` (m, world).
    pub fn placed(
        shape: Shape,
        rot: glam::DQuat,
        center: glam::DVec3,
        size: glam::DVec3,
        color: [f32; 3],
    ) -> Self {
        Instance {
            shape,
            model: Mat4::from_scale_rotation_translation(
                size.as_vec3(),
                rot.as_quat(),
                center.as_vec3(),
            ),
            color,
        }
    }

    /// A rod (the unit cylinder) of `radius` from `a` to `b`, m.
    pub fn rod(a: glam::DVec3, b: glam::DVec3, radius: f64, color: [f32; 3]) -> Self {
        let d = b - a;
        let len = d.length().max(1e-9);
        let rot = glam::DQuat::from_rotation_arc(glam::DVec3::Z, d / len);
        Self::placed(
            Shape::Cylinder,
            rot,
            0.5 * (a + b),
            glam::DVec3::new(2.0 * radius, 2.0 * radius, len),
            color,
        )
    }
}

/// GPU layout of an instance: four model-matrix columns and a colour.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub(crate) struct InstanceRaw {
    pub columns: [[f32; 4]; 4],
    pub color: [f32; 4],
}

impl From<&Instance> for InstanceRaw {
    fn from(i: &Instance) -> Self {
        Self {
            columns: i.model.to_cols_array_2d(),
            color: [i.color[0], i.color[1], i.color[2], 1.0],
        }
    }
}

/// Everything the renderer needs for one frame.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneFrame {
    /// The camera.
    pub camera: OrbitCamera,
    /// Solids to draw.
    pub instances: Vec<Instance>,
    /// Background colour, gamma-space RGB 0..1.
    pub background: [f32; 3],
}
