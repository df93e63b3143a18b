//! Chapter 10's sampling knobs as a chapter's own options: `--sampler`, `--seed`,
//! `--light-samples`, `--aperture`, `--focus-distance` and `--filter`, for the chapters
//! that place their rays with a sampler (10 takes all six; 11, the card, the four its one
//! light point and square-lens card have a use for). The samplers, the lens and the
//! filter themselves are [`crate::sampling`]'s; the points of an area light,
//! [`crate::light`]'s.

use super::{OwnFlag, Run, choice, in_range, number};
use crate::sampling::{Filter, SAMPLERS, Sampler, Sampling};
use crate::tracer::TraceSettings;

/// The most points of an area light `--light-samples` accepts.
pub const MAX_LIGHT_SAMPLES: u32 = 4096;

/// What the six options make of the chapter's sampling: its own settings until an option
/// changes them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SamplingArgs {
    pub sampling: Sampling,
    pub light_samples: u32,
}

impl SamplingArgs {
    /// The chapter's sampling as its settings have it, before any option.
    pub const fn of(settings: &TraceSettings) -> SamplingArgs {
        SamplingArgs {
            sampling: settings.sampling,
            light_samples: settings.light_samples,
        }
    }

    /// Puts what the options asked for into the run's settings, once every option is read:
    /// the lens is the library's to judge (`Lens::check`), and the two flags that make it
    /// depend on each other, so it is checked here, with both named.
    pub fn finish(&self, run: &mut Run) -> Result<(), String> {
        let lens = self.sampling.lens;
        lens.check().map_err(|reason| {
            format!(
                "--aperture {} --focus-distance {}: {reason}",
                lens.aperture, lens.focus_distance
            )
        })?;
        run.settings.sampling = self.sampling;
        run.settings.light_samples = self.light_samples;
        Ok(())
    }
}

/// A chapter that takes the sampling knobs keeps its [`SamplingArgs`] where [`flags`] can
/// reach them.
pub trait WithSampling {
    fn sampling(&self) -> &SamplingArgs;
    fn sampling_mut(&mut self) -> &mut SamplingArgs;
}

/// The six flags, in the order `--help` lists them, for a chapter's own table (a chapter
/// that takes fewer picks them out).
pub fn flags<O: WithSampling>() -> [OwnFlag<O>; 6] {
    [
        OwnFlag {
            flag: "--sampler",
            value: "NAME",
            help: "where a pixel's rays go: center, grid, jitter, random, r2, halton, sobol",
            default: |o| o.sampling().sampling.sampler.name().to_string(),
            set: |o, value| {
                let choices: Vec<(&str, Sampler)> =
                    SAMPLERS.iter().map(|&k| (k.name(), k)).collect();
                o.sampling_mut().sampling.sampler = choice("--sampler", value, &choices)?;
                Ok(())
            },
        },
        OwnFlag {
            flag: "--seed",
            value: "N",
            help: "another, equally good, set of random points (0..=2^64-1)",
            default: |o| o.sampling().sampling.seed.to_string(),
            set: |o, value| {
                let what = "a whole number from 0 to 2^64-1";
                o.sampling_mut().sampling.seed = number("--seed", value, what)?;
                Ok(())
            },
        },
        OwnFlag {
            flag: "--light-samples",
            value: "N",
            help: "points of each area light a hit is lit from (1..=4096)",
            default: |o| o.sampling().light_samples.to_string(),
            set: |o, value| {
                let most = u64::from(MAX_LIGHT_SAMPLES);
                o.sampling_mut().light_samples =
                    in_range("--light-samples", value, 1, most)? as u32;
                Ok(())
            },
        },
        // Whether the lens is one the tracer can use is `Lens::check`'s to say, once every
        // option is read (the two depend on each other): SamplingArgs::finish.
        OwnFlag {
            flag: "--aperture",
            value: "A",
            help: "the lens opening's diameter, scene units (0 = a pinhole; at most 2F)",
            default: |o| o.sampling().sampling.lens.aperture.to_string(),
            set: |o, value| {
                let a = number("--aperture", value, "a number of 0 or more")?;
                o.sampling_mut().sampling.lens.aperture = a;
                Ok(())
            },
        },
        OwnFlag {
            flag: "--focus-distance",
            value: "F",
            help: "distance along the view at which the lens is in focus (> 0)",
            default: |o| o.sampling().sampling.lens.focus_distance.to_string(),
            set: |o, value| {
                let f = number("--focus-distance", value, "a positive number")?;
                o.sampling_mut().sampling.lens.focus_distance = f;
                Ok(())
            },
        },
        OwnFlag {
            flag: "--filter",
            value: "F",
            help: "how a pixel's rays are weighted: box (its own square), tent (2 × 2 pixels)",
            default: |o| o.sampling().sampling.filter.name().to_string(),
            set: |o, value| {
                let filters = [("box", Filter::Box), ("tent", Filter::Tent)];
                o.sampling_mut().sampling.filter = choice("--filter", value, &filters)?;
                Ok(())
            },
        },
    ]
}
