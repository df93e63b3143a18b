//! Chapter 11 — the business card: Andrew Kensler's card-sized ray tracer, rebuilt from the
//! workbook's parts.
//!
//! Read `docs/ch11_card.md`, `src/card.rs` and `src/scenes/card.rs`. The image is the
//! card's "aek" in mirror spheres over a red and white floor: 512×512, 64 rays per pixel
//! through a lens focused 16 units out, one jittered point of the light per hit.
//! `--faithful` makes it the card's way instead: C's `rand()`, a square lens, bytes that
//! wrap past 255.
//!
//!     cargo run --bin ch11_card
//!     cargo run --bin ch11_card -- --faithful

use std::process::ExitCode;

use whitted::app::Chapter;
use whitted::app::SceneFn::Fixed;
use whitted::card::{self, Card};
use whitted::cli::{Frame, Opt};
use whitted::diagram;
use whitted::scenes::card::card;

/// The chapter, as its binary runs it and the tests read it.
pub fn chapter() -> Chapter<Card> {
    Chapter {
        name: "ch11_card",
        number: 11,
        title: "the business card: Kensler's ray tracer from the workbook's parts",
        scenes: &[("card", Fixed(card))],
        // No limit on depth, a SAH tree over the 49 spheres, Sobol's points, and a round
        // lens of the card's square lens's area, focused where the card's is.
        settings: card::settings(),
        // Pixel (266, 397) at 512×512: the floor in the soft edge of the "e"'s shadow.
        probe: (0.52, 0.777),
        // The card has no glass, one point of its light per hit and a box filter.
        leaves_out: &[
            Opt::Fresnel,
            Opt::MaterialStop,
            Opt::LightSamples,
            Opt::Filter,
        ],
        // The card's image: 512×512, 64 rays per pixel.
        frame: Frame {
            width: 512,
            height: 512,
            spp: 64,
        },
        diagram: diagram::CARD,
        // trace(): the card's; its own option: --faithful, the card's own pixels.
        own: Card { faithful: false },
    }
}

fn main() -> ExitCode {
    chapter().run()
}
