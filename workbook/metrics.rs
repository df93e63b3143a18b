//! How far one image is from another: the numbers every speed figure is reported beside.
//!
//! Errors are measured on the 8-bit sRGB values a viewer sees (what the PNG holds), over all
//! three channels of all pixels: RMSE, PSNR = 20·log₁₀(255 / RMSE) in dB (∞ for identical
//! images), and the largest difference of any channel.

use crate::output::Rgb8;

/// The error of an image against a reference of the same size.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImageError {
    /// Root mean square difference, in 8-bit levels.
    pub rmse: f64,
    /// Peak signal-to-noise ratio in dB; `f64::INFINITY` when the images are equal.
    pub psnr: f64,
    /// The largest difference of any channel of any pixel, in 8-bit levels.
    pub max: u8,
}

/// Compares `image` with `reference`; `None` if their sizes differ.
pub fn image_error(image: &Rgb8, reference: &Rgb8) -> Option<ImageError> {
    if (image.width, image.height) != (reference.width, reference.height) || image.bytes.is_empty()
    {
        return None;
    }
    let (mut sum, mut max) = (0.0f64, 0u8);
    for (&a, &b) in image.bytes.iter().zip(&reference.bytes) {
        let d = a.abs_diff(b);
        max = max.max(d);
        sum += f64::from(d) * f64::from(d);
    }
    let rmse = (sum / image.bytes.len() as f64).sqrt();
    let psnr = if rmse == 0.0 {
        f64::INFINITY
    } else {
        20.0 * (255.0 / rmse).log10()
    };
    Some(ImageError { rmse, psnr, max })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn image(bytes: Vec<u8>) -> Rgb8 {
        Rgb8 {
            width: 1,
            height: (bytes.len() / 3) as u32,
            bytes,
            nonfinite_pixels: 0,
        }
    }

    #[test]
    fn equal_images_have_no_error_and_infinite_psnr() {
        let a = image(vec![10, 20, 30]);
        assert_eq!(
            image_error(&a, &a),
            Some(ImageError {
                rmse: 0.0,
                psnr: f64::INFINITY,
                max: 0
            }),
            "an image against itself: RMSE 0, PSNR ∞, largest difference 0"
        );
    }

    #[test]
    fn rmse_and_psnr_of_a_known_difference() {
        // Differences 3, 4, 0 and 0, 0, 0 over six values: RMSE = √(25/6) = 2.0412;
        // PSNR = 20·log₁₀(255/2.0412) = 41.93 dB.
        let e = image_error(&image(vec![3, 4, 0, 0, 0, 0]), &image(vec![0; 6])).unwrap();
        assert!(
            (e.rmse - (25.0f64 / 6.0).sqrt()).abs() < 1e-12,
            "RMSE of differences 3, 4, 0, 0, 0, 0 is √(25/6) = 2.0412, got {}",
            e.rmse
        );
        assert!(
            (e.psnr - 41.933).abs() < 1e-3,
            "PSNR = 20·log₁₀(255/2.0412) = 41.933 dB, got {}",
            e.psnr
        );
        assert_eq!(
            e.max, 4,
            "the largest difference is 4 levels, got {}",
            e.max
        );
    }
}
