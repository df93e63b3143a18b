//! Chapter 9 — dispersion: an index of refraction for each wavelength.
//!
//! Read `docs/ch09_dispersion.md`, `src/dispersion/trace.rs`, `src/dispersion/mod.rs` and
//! `src/dispersion/spectrum.rs`. The image is a prism of flint glass fanning a narrow
//! lamp's white light into a spectrum (or, with `--scene ball`, a diamond ball showing
//! fire); the diagram follows one pixel's ray through the prism as it splits by wavelength.
//!
//!     cargo run --bin ch09_dispersion
//!     cargo run --bin ch09_dispersion -- --dispersion rgb
//!     cargo run --bin ch09_dispersion -- --scene ball --material sf11 --wavelengths 32

use std::process::ExitCode;

use whitted::app::Chapter;
use whitted::app::SceneFn::FromOptions;
use whitted::cli::Frame;
use whitted::diagram;
use whitted::dispersion::{self, Dispersion, Dispersive};
use whitted::tracer::TraceSettings;

/// The chapter, as its binary runs it and the tests read it.
pub fn chapter() -> Chapter<Dispersive> {
    Chapter {
        name: "ch09_dispersion",
        number: 9,
        title: "dispersion: an index of refraction for each wavelength",
        // The prism and the ball, of SF11 flint glass unless --material names another.
        scenes: &[
            ("prism", FromOptions(dispersion::prism)),
            ("ball", FromOptions(dispersion::ball)),
        ],
        // Chapter 6's settings. Depth 4: in, out, the lamp, and one reflection inside the
        // glass.
        settings: TraceSettings {
            max_depth: 4,
            ..TraceSettings::DEFAULT
        },
        // The centre pixel: the middle of the spectrum, through the prism.
        probe: (0.5, 0.5),
        leaves_out: &[],
        frame: Frame::VGA,
        diagram: diagram::DISPERSION,
        // trace(): chapter 6's, except that at the first surface whose index depends on the
        // wavelength, white light splits into 16 rays of one wavelength each.
        own: Dispersive::new(Dispersion::Spectral(16)),
    }
}

fn main() -> ExitCode {
    chapter().run()
}
