//! The report's chapter 9 section: what each way of tracing dispersion costs and how far it
//! is from a spectrum of 64 wavelengths.

use std::fmt::Write as _;

use tiny_skia::Pixmap;

use super::rows::{Row, Size, err, plot_rows, sample, table};
use super::sections::figure;
use whitted::dispersion::{Dispersion, SF11};
use whitted::ray::Ray;
use whitted::scenes::dispersion::prism;
use whitted::tracer::{TraceSettings, Tracer};

/// Chapter 9: the prism with dispersion off, rgb, and spectral with 4 to 32 wavelengths,
/// against 64 wavelengths. Returns rgb's RMSE and the fewest wavelengths that beat it.
pub(super) fn dispersion(
    md: &mut String,
    figures: &mut Vec<(String, Pixmap)>,
    size: Size,
) -> (f64, Option<u32>) {
    let _ = writeln!(md, "## Dispersion: rgb against a spectrum (chapter 9)\n");
    let reference_n = if size.quick { 16 } else { 64 };
    let _ = writeln!(
        md,
        "Chapter 9's prism of SF11 fanning a lamp's light, at its defaults (depth 4), with \
         `--dispersion off`, `rgb` and `spectral` with a few numbers of wavelengths, against \
         {reference_n} wavelengths. `off` puts the whole slit's image in one place, white; \
         `rgb` puts three single-channel images of it side by side and can show no yellow or \
         cyan, which need two channels lit by one wavelength; `spectral` spreads it into a \
         continuous band, with noise where its few wavelengths leave gaps \
         ([Chapter 9](ch09_dispersion.md)). The reference has its own noise: the gap between \
         the last rows and 0 is partly its.\n"
    );
    let scene = prism(&SF11);
    let settings = TraceSettings {
        max_depth: 4,
        ..TraceSettings::DEFAULT
    };
    let at =
        |mode: Dispersion| move |t: &mut Tracer, r: &Ray| whitted::dispersive::trace(t, mode, r);
    let reference = sample(
        &at(Dispersion::Spectral(reference_n)),
        &scene,
        &settings,
        1,
        Size { runs: 1, ..size },
    );
    let counts: &[u32] = if size.quick { &[4, 8] } else { &[4, 8, 16, 32] };
    let mut modes = vec![("off", Dispersion::Off), ("rgb", Dispersion::Rgb)];
    modes.extend(
        counts
            .iter()
            .map(|&n| ("spectral", Dispersion::Spectral(n))),
    );
    let mut rows = Vec::new();
    for (rule, mode) in modes {
        let sample = sample(&at(mode), &scene, &settings, 1, size);
        let error = err(&sample, &reference);
        let setting = match mode {
            Dispersion::Spectral(n) => format!("{n} wavelengths"),
            Dispersion::Rgb => "3 channels".to_string(),
            Dispersion::Off => "one index".to_string(),
        };
        rows.push(Row {
            rule,
            setting,
            sample,
            error,
        });
    }
    table(md, &rows);
    figures.push((
        "report-dispersion.png".into(),
        plot_rows(
            "dispersion: error against cost",
            &rows,
            &["off", "rgb", "spectral"],
        ),
    ));
    figure(
        md,
        "Error against rays per pixel, dispersion",
        "report-dispersion.png",
    );
    let rgb = rows[1].error.rmse;
    let beats = rows[2..]
        .iter()
        .zip(counts)
        .find(|(r, _)| r.error.rmse < rgb)
        .map(|(_, &n)| n);
    (rgb, beats)
}
