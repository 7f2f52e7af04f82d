//! Orbit camera about a target point in a z-up world (the rotor shaft is +z).

use glam::{Mat4, Vec3};

/// An orbit camera: azimuth and elevation about `target` at `distance`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// Point looked at, m.
    pub target: Vec3,
    /// Azimuth about +z, rad.
    pub yaw: f32,
    /// Elevation above the x-y plane, rad, kept inside (−π/2, π/2).
    pub pitch: f32,
    /// Distance from the target, m.
    pub distance: f32,
    /// Vertical field of view, rad.
    pub fov_y: f32,
}

impl OrbitCamera {
    /// Closest allowed distance, m.
    pub const MIN_DISTANCE: f32 = 0.5;
    /// Farthest allowed distance, m.
    pub const MAX_DISTANCE: f32 = 200.0;
    const PITCH_LIMIT: f32 = 1.5;

    /// A camera that frames a rotor of radius `radius` metres from above and to the side.
    pub fn framing(radius: f32) -> Self {
        Self {
            target: Vec3::new(0.0, 0.0, 0.0),
            yaw: -0.9,
            pitch: 0.45,
            distance: (radius * 2.6).clamp(Self::MIN_DISTANCE, Self::MAX_DISTANCE),
            fov_y: 45f32.to_radians(),
        }
    }

    /// Rotates by a mouse drag of (dx, dy) points.
    pub fn drag(&mut self, dx: f32, dy: f32) {
        self.yaw -= dx * 0.008;
        self.pitch = (self.pitch + dy * 0.008).clamp(-Self::PITCH_LIMIT, Self::PITCH_LIMIT);
    }

    /// Zooms by a wheel delta in points (positive zooms in).
    pub fn zoom(&mut self, wheel: f32) {
        // About 10 % of the distance for a wheel notch (100 points of scroll).
        let factor = (-wheel * 0.001).exp();
        self.distance = (self.distance * factor).clamp(Self::MIN_DISTANCE, Self::MAX_DISTANCE);
    }

    /// Zooms by a factor (a pinch's: above 1 zooms in).
    pub fn zoom_by(&mut self, factor: f32) {
        if factor.is_finite() && factor > 0.0 {
            self.distance = (self.distance / factor).clamp(Self::MIN_DISTANCE, Self::MAX_DISTANCE);
        }
    }

    /// Moves the target in the view plane by a drag of (dx, dy) points.
    pub fn pan(&mut self, dx: f32, dy: f32) {
        let forward = (self.target - self.eye()).normalize_or_zero();
        let right = forward.cross(Vec3::Z).normalize_or_zero();
        let up = right.cross(forward);
        let scale = self.distance * 0.0015;
        self.target += (-right * dx + up * dy) * scale;
    }

    /// Camera position, m.
    pub fn eye(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        self.target + self.distance * Vec3::new(cp * cy, cp * sy, sp)
    }

    /// View-projection matrix for a viewport of the given aspect ratio (width / height),
    /// with wgpu's depth range 0..1.
    pub fn view_proj(&self, aspect: f32) -> Mat4 {
        let view = glam::camera::rh::view::look_at_mat4(self.eye(), self.target, Vec3::Z);
        let near = (self.distance * 0.01).max(0.01);
        let far = self.distance * 20.0 + 50.0;
        // wgpu's clip space is y-up with depth 0..1, as Direct3D's.
        glam::camera::rh::proj::directx::perspective(self.fov_y, aspect.max(1e-3), near, far) * view
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn target_projects_to_the_centre() {
        let cam = OrbitCamera::framing(4.4);
        let p = cam.view_proj(1.5) * cam.target.extend(1.0);
        assert!((p.x / p.w).abs() < 1e-5 && (p.y / p.w).abs() < 1e-5);
        assert!((0.0..1.0).contains(&(p.z / p.w)));
    }

    #[test]
    fn a_framed_rotor_fits_the_view_whole() {
        // Tips of a disc of radius r, at every 5° of azimuth, coned ±10 % of r, in a wide
        // desktop view (2.6:1) and a phone's (1.4:1): all inside the picture.
        let r = 5.8_f32;
        let cam = OrbitCamera::framing(r);
        for aspect in [2.6_f32, 1.4] {
            let vp = cam.view_proj(aspect);
            for k in 0..72 {
                let psi = (k as f32 * 5.0).to_radians();
                for z in [-0.1 * r, 0.1 * r] {
                    let p = vp * glam::Vec4::new(r * psi.cos(), r * psi.sin(), z, 1.0);
                    let (x, y) = (p.x / p.w, p.y / p.w);
                    assert!(
                        x.abs() < 0.95 && y.abs() < 0.95,
                        "aspect {aspect}, ψ {k}×5°: ({x}, {y})"
                    );
                }
            }
        }
    }

    #[test]
    fn zoom_and_pitch_stay_in_range() {
        let mut cam = OrbitCamera::framing(4.4);
        cam.zoom(1e6);
        assert_eq!(cam.distance, OrbitCamera::MIN_DISTANCE);
        cam.zoom(-1e6);
        assert_eq!(cam.distance, OrbitCamera::MAX_DISTANCE);
        cam.drag(0.0, 1e6);
        assert!(cam.pitch <= 1.5);
        // A pinch: spreading the fingers to twice their distance halves the camera's.
        let mut cam = OrbitCamera::framing(4.4);
        let d = cam.distance;
        cam.zoom_by(2.0);
        assert!((cam.distance - 0.5 * d).abs() < 1e-5);
        for bad in [0.0, -1.0, f32::NAN, f32::INFINITY] {
            cam.zoom_by(bad);
        }
        assert!((cam.distance - 0.5 * d).abs() < 1e-5);
    }
}
