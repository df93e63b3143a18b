//! A per-pixel count as a heat map, with a colour bar: chapter 7's depth reached and rays
//! traced per pixel, beside the render.

use glam::{Vec2, Vec3};
use tiny_skia::Pixmap;

use super::{Anchor, Canvas, LABEL_SIZE, TITLE_SIZE, palette};

/// Margins around the map: room for the title above and the colour bar on the right.
const TOP: u32 = 50;
const RIGHT: u32 = 170;
const BOTTOM: u32 = 20;

/// The colour of `x ∈ [0, 1]` on a perceptually even scale (viridis, five stops, linear in
/// sRGB between them): dark blue for little, yellow for much.
pub fn viridis(x: f32) -> [u8; 3] {
    const STOPS: [Vec3; 5] = [
        Vec3::new(68.0, 1.0, 84.0),
        Vec3::new(59.0, 82.0, 139.0),
        Vec3::new(33.0, 145.0, 140.0),
        Vec3::new(94.0, 201.0, 98.0),
        Vec3::new(253.0, 231.0, 37.0),
    ];
    let x = if x.is_finite() {
        x.clamp(0.0, 1.0)
    } else {
        0.0
    } * 4.0;
    let i = (x.floor() as usize).min(3);
    let c = STOPS[i].lerp(STOPS[i + 1], x - i as f32);
    [c.x.round() as u8, c.y.round() as u8, c.z.round() as u8]
}

/// Draws `values` (row-major, `width × height`) as a heat map from 0 to their maximum.
pub fn draw(values: &[u32], width: u32, height: u32, title: &str, unit: &str) -> Pixmap {
    let mut canvas = Canvas::with_size(width + RIGHT + 20, (height + TOP + BOTTOM).max(320));
    let max = values.iter().copied().max().unwrap_or(0).max(1);
    let rgb: Vec<u8> = values
        .iter()
        .flat_map(|&v| viridis(v as f32 / max as f32))
        .collect();
    if rgb.len() == (width * height * 3) as usize {
        canvas.blit_rgb(10, TOP, width, height, &rgb);
    }
    canvas.text_px(
        title,
        TITLE_SIZE * 0.8,
        Vec2::new(10.0, 24.0),
        Anchor::Left,
        palette::BLACK,
    );
    // The colour bar, 0 at the bottom, the maximum at the top.
    let (bar_x, bar_h) = (width + 40, 240.min(height.max(120)));
    let bar: Vec<u8> = (0..bar_h)
        .flat_map(|row| {
            let c = viridis(1.0 - row as f32 / (bar_h - 1).max(1) as f32);
            std::iter::repeat_n(c, 24).flatten()
        })
        .collect();
    canvas.blit_rgb(bar_x, TOP, 24, bar_h, &bar);
    let label = |v: u32| format!("{v} {unit}");
    canvas.text_px(
        &label(max),
        LABEL_SIZE,
        Vec2::new(bar_x as f32 + 32.0, TOP as f32 + 6.0),
        Anchor::Left,
        palette::BLACK,
    );
    canvas.text_px(
        &label(max / 2),
        LABEL_SIZE,
        Vec2::new(bar_x as f32 + 32.0, (TOP + bar_h / 2) as f32),
        Anchor::Left,
        palette::BLACK,
    );
    canvas.text_px(
        &label(0),
        LABEL_SIZE,
        Vec2::new(bar_x as f32 + 32.0, (TOP + bar_h) as f32 - 6.0),
        Anchor::Left,
        palette::BLACK,
    );
    let mean = values.iter().map(|&v| f64::from(v)).sum::<f64>() / values.len().max(1) as f64;
    canvas.text_px(
        &format!("mean {mean:.2}"),
        LABEL_SIZE,
        Vec2::new(bar_x as f32, (TOP + bar_h) as f32 + 30.0),
        Anchor::Left,
        palette::BLACK,
    );
    canvas.into_pixmap()
}
