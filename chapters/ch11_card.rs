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
use std::sync::LazyLock;

use whitted::Vec3;
use whitted::app::Chapter;
use whitted::app::SceneFn::Fixed;
use whitted::card::{self, Faithful};
use whitted::cli::{Frame, Opt};
use whitted::diagram::{self, Diagram, Drawing, Figure};
use whitted::own::sampling::{self, SamplingArgs, WithSampling};
use whitted::own::{Own, OwnFlag, Run};
use whitted::ray::Ray;
use whitted::raylog::Shade;
use whitted::render::PixelRule;
use whitted::scenes::card::card;
use whitted::tracer::Tracer;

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
        // The card has no glass (and one point of its light per hit, and a box filter: it
        // takes four of chapter 10's sampling knobs, not --light-samples or --filter).
        leaves_out: &[Opt::Fresnel, Opt::MaterialStop],
        // The card's image: 512×512, 64 rays per pixel.
        frame: Frame {
            width: 512,
            height: 512,
            spp: 64,
        },
        diagram: diagram::CARD,
        // trace(): the card's; its own option: --faithful, the card's own pixels.
        own: Card {
            faithful: false,
            sampling: SamplingArgs::of(&card::settings()),
        },
    }
}

fn main() -> ExitCode {
    chapter().run()
}

/// What chapter 11 brings of its own: the card's `trace()`, and `--faithful`, which makes
/// each pixel the card's way and draws the card's square lens.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Card {
    pub faithful: bool,
    pub sampling: SamplingArgs,
}

impl WithSampling for Card {
    fn sampling(&self) -> &SamplingArgs {
        &self.sampling
    }
    fn sampling_mut(&mut self) -> &mut SamplingArgs {
        &mut self.sampling
    }
}

/// Four of chapter 10's sampling knobs, then `--faithful`.
static FLAGS: LazyLock<[OwnFlag<Card>; 5]> = LazyLock::new(|| {
    let [sampler, seed, _, aperture, focus, _] = sampling::flags();
    [sampler, seed, aperture, focus, FAITHFUL]
});

const FAITHFUL: OwnFlag<Card> = OwnFlag {
    flag: "--faithful",
    value: "",
    help: "the card's own choices: C's rand(), a square lens, bytes that wrap past 255",
    default: |_| "off: the workbook's samplers, lens and sRGB".to_string(),
    set: |o, _| {
        o.faithful = true;
        Ok(())
    },
};

impl Own for Card {
    #[inline]
    fn trace(&self, tracer: &mut Tracer, ray: &Ray) -> Vec3 {
        card::trace(tracer, ray)
    }

    fn shade(&self) -> Shade {
        card::card_note_terms
    }

    fn flags() -> &'static [OwnFlag<Self>] {
        &*FLAGS
    }

    /// The card's own choices leave nothing for the workbook's to choose.
    fn finish(&mut self, mut run: Run, given: &dyn Fn(&str) -> bool) -> Result<(), String> {
        self.sampling.finish(&mut run)?;
        let own = [
            "--sampler",
            "--seed",
            "--aperture",
            "--focus-distance",
            "--offset",
        ];
        match own.iter().find(|f| self.faithful && given(f)) {
            Some(flag) => Err(format!(
                "--faithful uses the card's own random numbers, lens and t > 0.01: give it without {flag}"
            )),
            None => Ok(()),
        }
    }

    fn json(&self) -> String {
        let faithful = if self.faithful {
            ",\"faithful\":true"
        } else {
            ""
        };
        faithful.to_string()
    }

    fn name_parts(&self) -> Vec<String> {
        self.faithful
            .then(|| "faithful".to_string())
            .into_iter()
            .collect()
    }

    fn pixels(&self) -> Option<&dyn PixelRule> {
        self.faithful.then_some(&Faithful as &dyn PixelRule)
    }

    fn draw(&self, d: &Drawing, _: &Diagram) -> Figure {
        diagram::card_figure(d, self.faithful)
    }
}
