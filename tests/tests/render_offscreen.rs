//! Renders the 3D scene of the seed helicopter offscreen on whatever adapter wgpu finds (Mesa
//! lavapipe on a machine without a GPU), reads the image back and checks that the blades were
//! drawn: the pixels at the projected blade mid-spans carry each blade's colour, and the corner
//! shows the background.

use glam::Vec4Swizzles as _;
use rotorlab::models::helicopter::{BodyKind, Simulation};
use rotorlab::scenario::Scenario;
use rotorlab_web::render::{OrbitCamera, SceneFrame, SceneRenderer};
use rotorlab_web::{BLADE_COLORS, HelicopterScene};

const W: u32 = 320;
const H: u32 = 240;

fn device() -> (wgpu::Device, wgpu::Queue, String) {
    let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle();
    descriptor.backends = wgpu::Backends::VULKAN | wgpu::Backends::GL;
    let instance = wgpu::Instance::new(descriptor);
    let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
        power_preference: wgpu::PowerPreference::LowPower,
        ..Default::default()
    }))
    .expect("no wgpu adapter: install mesa-vulkan-drivers (lavapipe) for CPU rendering");
    let name = format!(
        "{:?} {}",
        adapter.get_info().backend,
        adapter.get_info().name
    );
    let (device, queue) =
        pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor::default()))
            .expect("device");
    (device, queue, name)
}

fn render(frame: &SceneFrame) -> (Vec<u8>, String) {
    let (device, queue, adapter) = device();
    let mut renderer = SceneRenderer::new(&device, wgpu::TextureFormat::Rgba8Unorm);
    let mut encoder = device.create_command_encoder(&Default::default());
    renderer.prepare(&device, &queue, &mut encoder, [W, H], frame);
    let row = (W * 4).div_ceil(256) * 256;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: None,
        size: u64::from(row * H),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    encoder.copy_texture_to_buffer(
        wgpu::TexelCopyTextureInfo {
            texture: renderer.color_texture().expect("rendered"),
            mip_level: 0,
            origin: wgpu::Origin3d::ZERO,
            aspect: wgpu::TextureAspect::All,
        },
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(row),
                rows_per_image: Some(H),
            },
        },
        wgpu::Extent3d {
            width: W,
            height: H,
            depth_or_array_layers: 1,
        },
    );
    queue.submit([encoder.finish()]);
    buffer.map_async(wgpu::MapMode::Read, .., |r| r.expect("map"));
    device
        .poll(wgpu::PollType::wait_indefinitely())
        .expect("poll");
    let data = buffer.get_mapped_range(..).expect("mapped").to_vec();
    let mut pixels = Vec::with_capacity((W * H * 4) as usize);
    for y in 0..H {
        let start = (y * row) as usize;
        pixels.extend_from_slice(&data[start..start + (W * 4) as usize]);
    }
    (pixels, adapter)
}

fn pixel(pixels: &[u8], x: u32, y: u32) -> [u8; 3] {
    let k = ((y * W + x) * 4) as usize;
    [pixels[k], pixels[k + 1], pixels[k + 2]]
}

/// Index of the largest channel.
fn dominant_channel(p: [f32; 3]) -> usize {
    (0..3)
        .max_by(|&a, &b| p[a].total_cmp(&p[b]))
        .expect("three channels")
}

#[test]
fn offscreen_render_draws_the_blades() {
    let scenario = Scenario::preset("seed-spinup").unwrap();
    let mut sim = Simulation::new(&scenario).unwrap();
    let poses = sim.body_poses().to_vec();
    let mut instances = Vec::new();
    HelicopterScene::default().instances(&poses, &[], 1.0, &mut instances);
    // Look down from high above so blade mid-spans are unoccluded and their screen positions known.
    let camera = OrbitCamera {
        pitch: 1.45,
        ..OrbitCamera::framing(6.0)
    };
    let background = [0.1, 0.1, 0.1];
    let frame = SceneFrame {
        camera,
        instances,
        background,
    };
    let (pixels, adapter) = render(&frame);
    eprintln!("rendered on {adapter}");

    let bg = pixel(&pixels, 2, 2);
    let expected_bg = background.map(|c| (c * 255.0).round() as i32);
    for c in 0..3 {
        assert!(
            (i32::from(bg[c]) - expected_bg[c]).abs() <= 2,
            "background {bg:?}"
        );
    }
    let view_proj = camera.view_proj(W as f32 / H as f32);
    let mut seen = std::collections::HashSet::new();
    for pose in &poses {
        let BodyKind::Blade { index, .. } = pose.kind else {
            continue;
        };
        // 60 % out along the blade's box, on its top face.
        let mut local = pose.center * 1.2;
        local.z += 0.5 * pose.size.z;
        let mid = pose.position + pose.rotation * local;
        let clip =
            view_proj * glam::Vec3::new(mid.x as f32, mid.y as f32, mid.z as f32).extend(1.0);
        let ndc = clip.xy() / clip.w;
        let x = ((ndc.x * 0.5 + 0.5) * W as f32) as u32;
        let y = ((0.5 - ndc.y * 0.5) * H as f32) as u32;
        let p = pixel(&pixels, x, y);
        let color = BLADE_COLORS[index % BLADE_COLORS.len()];
        assert_eq!(
            dominant_channel(p.map(f32::from)),
            dominant_channel(color),
            "blade {} at pixel ({x}, {y}) shows {p:?}, expected colour {color:?}",
            index + 1
        );
        assert_ne!(p, bg, "blade {} pixel is background", index + 1);
        seen.insert(p);
    }
    assert_eq!(seen.len(), 4, "four blades, each in its own colour");
}
