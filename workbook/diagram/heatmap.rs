//! A per-pixel count as a heat map, with a colour bar: chapter 7's depth reached and rays
//! traced per pixel, beside the render.

use super::canvas::Canvas;
use super::kit::{Anchor, LABEL_SIZE, TITLE_SIZE, palette};
use crate::own::figure::Figure;
use glam::{Vec2, Vec3};
use tiny_skia::Pixmap;

/// Margins around the map: room for the title above and below the bar for its mean.
const TOP: u32 = 50;
const BOTTOM: u32 = 20;
const MEAN: u32 = 45;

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
    figure(values, width, height, title, unit).pixmap
}

/// [`draw`]'s figure, with its count of texts cut at the edge.
fn figure(values: &[u32], width: u32, height: u32, title: &str, unit: &str) -> Figure {
    // The colour bar is as tall as the map, between 120 and 240 pixels, with its mean below.
    let bar_h = 240.min(height.max(120));
    let max = values.iter().copied().max().unwrap_or(0).max(1);
    let mean = values.iter().map(|&v| f64::from(v)).sum::<f64>() / values.len().max(1) as f64;
    let (label, mean) = (|v: u32| format!("{v} {unit}"), format!("mean {mean:.2}"));
    // As wide as the map and the bar with its labels (or the mean below it), or as the
    // title over a tiny map.
    let text_w = |t: &str, size: f32| super::text::width(t, size).ceil() as u32;
    // At least 138 pixels, the room the bar always had, so that the usual maps keep their size.
    let right = (32 + text_w(&label(max), LABEL_SIZE))
        .max(text_w(&mean, LABEL_SIZE))
        .max(138);
    let mut canvas = Canvas::with_size(
        (width + 40 + right + 12).max(text_w(title, TITLE_SIZE * 0.8) + 20),
        TOP + height.max(bar_h + MEAN) + BOTTOM,
    );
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
    let bar_x = width + 40;
    let bar: Vec<u8> = (0..bar_h)
        .flat_map(|row| {
            let c = viridis(1.0 - row as f32 / (bar_h - 1).max(1) as f32);
            std::iter::repeat_n(c, 24).flatten()
        })
        .collect();
    canvas.blit_rgb(bar_x, TOP, 24, bar_h, &bar);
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
    canvas.text_px(
        &mean,
        LABEL_SIZE,
        Vec2::new(bar_x as f32, (TOP + bar_h) as f32 + 30.0),
        Anchor::Left,
        palette::BLACK,
    );
    canvas.into_figure()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_text_of_a_heat_map_fits_whatever_the_image_size() {
        // The title, the bar's three labels and the mean below it: at 320×240 the mean once
        // fell below the picture's edge, where nobody could read it.
        for (w, h) in [(8, 6), (64, 48), (320, 240), (640, 480), (1920, 1080)] {
            let values: Vec<u32> = (0..w * h).collect();
            let f = figure(&values, w, h, "rays traced per pixel (all kinds)", "rays");
            assert_eq!(
                f.texts_cut, 0,
                "a heat map of a {w}×{h} image cuts {} of its texts at the edge",
                f.texts_cut
            );
        }
    }
}
