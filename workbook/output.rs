//! From linear colour to a PNG file: sRGB encoding, a count of non-finite pixels, and a write
//! that leaves either the whole file or nothing.

use std::fs;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use glam::Vec3;
use image::ImageEncoder;
use image::codecs::png::PngEncoder;

/// The colour a non-finite pixel is painted, so that it cannot hide as black.
pub const NONFINITE_COLOR: [u8; 3] = [255, 0, 255];

// ANCHOR: linear_to_srgb
/// The sRGB transfer function (IEC 61966-2-1) of one linear channel in `[0, 1]`.
pub fn linear_to_srgb(c: f32) -> f32 {
    if c <= 0.003_130_8 {
        12.92 * c
    } else {
        1.055 * c.powf(1.0 / 2.4) - 0.055
    }
}
// ANCHOR_END: linear_to_srgb

/// The inverse of [`linear_to_srgb`]: an sRGB-encoded value in `[0, 1]` to linear light.
pub fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.040_45 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// One linear channel to an 8-bit sRGB value: clamped to `[0, 1]`, encoded, rounded.
pub fn encode_channel(c: f32) -> u8 {
    (linear_to_srgb(c.clamp(0.0, 1.0)) * 255.0).round() as u8
}

/// An 8-bit sRGB image made from linear pixels.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rgb8 {
    pub width: u32,
    pub height: u32,
    /// `width · height · 3` bytes, row-major, top row first.
    pub bytes: Vec<u8>,
    /// Pixels with a NaN or infinite channel before encoding (painted [`NONFINITE_COLOR`]).
    pub nonfinite_pixels: usize,
}

/// Encodes linear pixels as sRGB bytes. Every non-finite pixel is counted *before* it could
/// be clamped or cast (`NaN as u8` is a silent 0) and painted magenta.
pub fn to_srgb8(width: u32, height: u32, pixels: &[Vec3]) -> Rgb8 {
    let mut bytes = Vec::with_capacity(pixels.len() * 3);
    let mut nonfinite_pixels = 0;
    for p in pixels {
        if p.is_finite() {
            bytes.extend([
                encode_channel(p.x),
                encode_channel(p.y),
                encode_channel(p.z),
            ]);
        } else {
            nonfinite_pixels += 1;
            bytes.extend(NONFINITE_COLOR);
        }
    }
    Rgb8 {
        width,
        height,
        bytes,
        nonfinite_pixels,
    }
}

/// The colour type of a PNG to write.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PngColor {
    Rgb8,
    Rgba8,
}

/// Writes a PNG whole or not at all: into a temporary file beside `path`, then renamed over
/// it. If anything fails, the temporary file is removed and `path` is untouched.
pub fn write_png_atomic(
    path: &Path,
    width: u32,
    height: u32,
    color: PngColor,
    bytes: &[u8],
) -> io::Result<()> {
    let tmp = temporary_path(path);
    let result = (|| {
        let mut file = BufWriter::new(fs::File::create(&tmp)?);
        let color = match color {
            PngColor::Rgb8 => image::ExtendedColorType::Rgb8,
            PngColor::Rgba8 => image::ExtendedColorType::Rgba8,
        };
        PngEncoder::new(&mut file)
            .write_image(bytes, width, height, color)
            .map_err(io::Error::other)?;
        file.flush()?;
        file.get_ref().sync_all()?;
        drop(file);
        fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = fs::remove_file(&tmp);
    }
    result
}

/// `dir/.name.tmp-PID` beside `path`: same folder, so the rename is atomic.
fn temporary_path(path: &Path) -> PathBuf {
    let name = path
        .file_name()
        .map_or("image".into(), |n| n.to_string_lossy());
    path.with_file_name(format!(".{name}.tmp-{}", std::process::id()))
}

/// Can a file be created in the folder of `path`? Checked before rendering, so that a bad
/// output path is an argument error found in a millisecond, not after the render. The probe
/// file is removed again.
pub fn check_writable(path: &Path) -> Result<(), String> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    if !dir.is_dir() {
        return Err(format!("the folder {} does not exist", dir.display()));
    }
    if path.is_dir() {
        return Err(format!("{} is a folder, not a file name", path.display()));
    }
    let probe = temporary_path(path);
    match fs::File::create(&probe) {
        Ok(_) => {
            let _ = fs::remove_file(&probe);
            Ok(())
        }
        Err(e) => Err(format!("cannot write into {}: {e}", dir.display())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn srgb_end_points_and_the_linear_toe() {
        let (black, white) = (encode_channel(0.0), encode_channel(1.0));
        assert_eq!(black, 0, "linear 0 must encode to sRGB byte 0, got {black}");
        assert_eq!(
            white, 255,
            "linear 1 must encode to sRGB byte 255, got {white}"
        );
        // 18 % grey is 118 in sRGB: 1.055 · 0.18^(1/2.4) − 0.055 = 0.4614, · 255 = 117.66.
        let grey = encode_channel(0.18);
        assert_eq!(
            grey, 118,
            "18 % grey must encode to 118 (1.055·0.18^(1/2.4) − 0.055 = 0.4614 of 255), got \
             {grey}: is the curve applied, with its exponent 1/2.4?"
        );
        // Below the toe the curve is the line 12.92 c.
        let toe = linear_to_srgb(0.001);
        assert!(
            (toe - 0.01292).abs() < 1e-7,
            "below the toe sRGB is the line 12.92·c: 0.001 must give 0.01292, got {toe}"
        );
    }

    #[test]
    fn nan_pixels_are_counted_and_painted_not_hidden_as_black() {
        let img = to_srgb8(
            3,
            1,
            &[Vec3::ZERO, Vec3::new(f32::NAN, 0.0, 0.0), Vec3::INFINITY],
        );
        assert_eq!(
            img.nonfinite_pixels, 2,
            "a NaN pixel and an infinite one must both be counted as not finite"
        );
        assert_eq!(
            &img.bytes[3..6],
            &NONFINITE_COLOR,
            "a NaN pixel must be painted in the marker colour, not hidden as black"
        );
    }
}
