//! Chapter 12 — Whitted 1980: the paper's illumination model, term by term, beside the
//! workbook's.
//!
//! Read `docs/ch12_whitted1980.md` and `src/whitted1980.rs`. The image is a glass sphere in
//! front of a mirror sphere over a red and yellow checkerboard, shaded with the paper's
//! `I = I_a + k_d Σ (N·L_j) + k_s Σ (N·L'_j)^n + k_s S + k_t T`; `--model workbook` shades
//! it with chapter 6's `trace()` (Fresnel, error-bound offsets) instead.
//!
//!     cargo run --bin ch12_whitted1980
//!     cargo run --bin ch12_whitted1980 -- --model workbook

use std::process::ExitCode;

use whitted::app::Chapter;
use whitted::app::SceneFn::Fixed;
use whitted::cli::{Frame, Opt};
use whitted::diagram;
use whitted::scenes::whitted1980::whitted1980;
use whitted::whitted1980::{self, Whitted1980};

/// The chapter, as its binary runs it and the tests read it.
pub fn chapter() -> Chapter<Whitted1980> {
    Chapter {
        name: "ch12_whitted1980",
        number: 12,
        title: "Whitted 1980: the paper's illumination model beside the workbook's",
        scenes: &[("whitted1980", Fixed(whitted1980))],
        // The paper's fixed t_min, depth 6, no tree.
        settings: whitted1980::settings(),
        // Pixel (258, 240) at 640×480: the mirror sphere, where it reflects the glass
        // sphere, which sends S back to the mirror and T through itself.
        probe: (0.404, 0.5),
        // The paper's model has no Fresnel split and point lights through a pinhole.
        #[rustfmt::skip]
        leaves_out: &[
            Opt::Fresnel, Opt::MaterialStop, Opt::Sampler, Opt::Seed, Opt::LightSamples,
            Opt::Aperture, Opt::FocusDistance, Opt::Filter,
        ],
        frame: Frame::VGA,
        diagram: diagram::WHITTED1980,
        // trace(): the paper's model, or with --model workbook chapter 6's; and Whitted's
        // adaptive supersampling (--adaptive, --max-level).
        own: Whitted1980::PAPER,
    }
}

fn main() -> ExitCode {
    chapter().run()
}
