//! Chapter 10 — sampling: where a pixel's rays go, soft shadows from area lights, a lens.
//!
//! Read `docs/ch10_sampling.md`, `src/sampling/mod.rs` and `src/light.rs`. The image is
//! three spheres in depth under a ball of light and a glowing square, whose shadows have
//! penumbras; `--aperture` opens a lens focused at `--focus-distance`. The diagram shows,
//! for the probe pixel, where each sampler puts its rays, the lens with a bundle of rays
//! through it, and each light as its hit sees it, with the blocked samples marked.
//!
//!     cargo run --bin ch10_sampling
//!     cargo run --bin ch10_sampling -- --spp 16 --sampler random
//!     cargo run --bin ch10_sampling -- --spp 64 --aperture 0.3 --light-samples 4

use std::process::ExitCode;
use std::sync::LazyLock;

use whitted::Vec3;
use whitted::app::Chapter;
use whitted::app::SceneFn::Fixed;
use whitted::cli::Frame;
use whitted::diagram;
use whitted::own::adaptive::{self, AdaptiveArgs, WithAdaptive};
use whitted::own::sampling::{self, SamplingArgs, WithSampling};
use whitted::own::{Own, OwnFlag, Run};
use whitted::ray::Ray;
use whitted::render::PixelRule;
use whitted::sampling::{Filter, Lens, Sampler, Sampling};
use whitted::scenes::sampling::{FOCUS_DISTANCE, garden};
use whitted::tracer::{TraceSettings, Tracer};

/// The chapter, as its binary runs it and the tests read it.
pub fn chapter() -> Chapter<Supersampling> {
    Chapter {
        name: "ch10_sampling",
        number: 10,
        title: "sampling: where a pixel's rays go, soft shadows, a lens",
        scenes: &[("garden", Fixed(garden))],
        settings: SETTINGS,
        // Pixel (300, 330) at 640×480: the floor in the middle sphere's soft shadow.
        probe: (0.47, 0.69),
        leaves_out: &[],
        frame: Frame::VGA,
        diagram: diagram::SAMPLING,
        // trace(): chapter 6's, whose direct illumination now samples area lights; its own
        // options: the sampling knobs, and Whitted's adaptive supersampling.
        own: Supersampling {
            sampling: SamplingArgs::of(&SETTINGS),
            adaptive: AdaptiveArgs::OFF,
        },
    }
}

/// Chapter 6's tracer; each area light lights a hit from 16 of its points, placed by
/// Halton's sequence; a pinhole until --aperture opens the lens.
const SETTINGS: TraceSettings = TraceSettings {
    max_depth: 6,
    light_samples: 16,
    sampling: Sampling {
        sampler: Sampler::Halton,
        seed: 0,
        lens: Lens {
            aperture: 0.0,
            focus_distance: FOCUS_DISTANCE,
        },
        filter: Filter::Box,
    },
    ..TraceSettings::DEFAULT
};

fn main() -> ExitCode {
    chapter().run()
}

/// What chapter 10 brings of its own: chapter 6's `trace()` (whose direct illumination
/// now samples area lights, and whose primary rays the sampling places), the sampling
/// knobs (sampler, seed, light samples, lens, filter), and Whitted's adaptive
/// supersampling when `--adaptive` asks for it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Supersampling {
    pub sampling: SamplingArgs,
    pub adaptive: AdaptiveArgs,
}

impl WithSampling for Supersampling {
    fn sampling(&self) -> &SamplingArgs {
        &self.sampling
    }
    fn sampling_mut(&mut self) -> &mut SamplingArgs {
        &mut self.sampling
    }
}

impl WithAdaptive for Supersampling {
    fn adaptive(&mut self) -> &mut AdaptiveArgs {
        &mut self.adaptive
    }
}

static FLAGS: LazyLock<Vec<OwnFlag<Supersampling>>> = LazyLock::new(|| {
    let (knobs, adaptive) = (sampling::flags(), adaptive::flags());
    knobs.into_iter().chain(adaptive).collect()
});

impl Own for Supersampling {
    #[inline]
    fn trace(&self, tracer: &mut Tracer, ray: &Ray) -> Vec3 {
        tracer.trace_primary(ray)
    }

    fn flags() -> &'static [OwnFlag<Self>] {
        &FLAGS
    }

    fn finish(&mut self, mut run: Run, _: &dyn Fn(&str) -> bool) -> Result<(), String> {
        self.sampling.finish(&mut run)?;
        self.adaptive.finish(&run)
    }

    fn name_parts(&self) -> Vec<String> {
        self.adaptive.name_part().into_iter().collect()
    }

    fn pixels(&self) -> Option<&dyn PixelRule> {
        self.adaptive.pixels()
    }
}
