//! The options that arrive after chapter 1, in one table: what `--help` says of each, its
//! default, and the chapter that brings it (for the "arrives in" message).

use std::path::PathBuf;

use super::{MAX_COUNT, MAX_DEPTH, Options, choice, in_range, number};
use crate::adaptive::MAX_LEVEL;
use crate::bvh::BvhKind;
use crate::dispersion::{self, Dispersion, MAX_WAVELENGTHS};
use crate::sampling::{Filter, SAMPLERS, Sampler};

/// `--max-level` when `--adaptive` is given alone.
pub const DEFAULT_MAX_LEVEL: u32 = 3;

/// The most points of an area light `--light-samples` accepts.
pub const MAX_LIGHT_SAMPLES: u32 = 4096;
use crate::offset::{FIXED_T_MIN, OffsetPolicy};
use crate::refraction::Fresnel;
use crate::tracer::TraceSettings;
use crate::whitted1980::Model;

/// An option that arrives in a later chapter. A chapter lists those it accepts; the
/// others are refused with a message that says where they arrive ([`LATER`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Opt {
    Offset,
    MaxDepth,
    Fresnel,
    MinWeight,
    MaterialStop,
    Bvh,
    Count,
    Mesh,
    Dispersion,
    Wavelengths,
    Material,
    Sampler,
    Seed,
    LightSamples,
    Aperture,
    FocusDistance,
    Adaptive,
    MaxLevel,
    Filter,
    Faithful,
    Model,
}

/// What the help and the error messages say about a later option.
pub struct Later {
    pub opt: Opt,
    /// The flag, with the placeholder of its value (none for a flag that takes no value), as
    /// `--help` shows it.
    pub flag: &'static str,
    pub value: &'static str,
    /// One line for `--help`; the default is added from the chapter's settings.
    pub help: &'static str,
    /// The chapter it arrives in, and the idea that brings it.
    pub arrives: &'static str,
    pub idea: &'static str,
}

/// Every option that arrives after chapter 1, in the order `--help` lists them.
pub const LATER: [Later; 21] = [
    Later {
        opt: Opt::Offset,
        flag: "--offset",
        value: "POLICY",
        help: "where rays spawned from a surface start: bound (error bound), fixed (t_min 1e-4), none",
        arrives: "ch04_shadows",
        idea: "spawned rays",
    },
    Later {
        opt: Opt::MaxDepth,
        flag: "--max-depth",
        value: "N",
        help: "deepest recursion (reflections and refractions)",
        arrives: "ch05_reflection",
        idea: "recursion",
    },
    Later {
        opt: Opt::Fresnel,
        flag: "--fresnel",
        value: "F",
        help: "how glass splits reflection and refraction: exact, schlick",
        arrives: "ch06_refraction",
        idea: "refraction",
    },
    Later {
        opt: Opt::MinWeight,
        flag: "--min-weight",
        value: "W",
        help: "stop a branch when its weight falls below W (0 = never)",
        arrives: "ch07_termination",
        idea: "the stopping rules",
    },
    Later {
        opt: Opt::MaterialStop,
        flag: "--material-stop",
        value: "S",
        help: "on: no ray a material gives no weight; off, to compare",
        arrives: "ch07_termination",
        idea: "the stopping rules",
    },
    Later {
        opt: Opt::Bvh,
        flag: "--bvh",
        value: "KIND",
        help: "the tree over the objects: sah, midpoint, none (test every object)",
        arrives: "ch08_acceleration",
        idea: "a spatial data structure",
    },
    Later {
        opt: Opt::Count,
        flag: "--count",
        value: "N",
        help: "spheres in the spheres scene (1..=1000000)",
        arrives: "ch08_acceleration",
        idea: "a spatial data structure",
    },
    Later {
        opt: Opt::Mesh,
        flag: "--mesh",
        value: "FILE.obj",
        help: "the mesh scene's glass object, from a Wavefront OBJ file (fitted to a unit ball)",
        arrives: "ch08_acceleration",
        idea: "a spatial data structure",
    },
    Later {
        opt: Opt::Dispersion,
        flag: "--dispersion",
        value: "MODE",
        help: "an index per wavelength: off (one index), rgb (three), spectral (--wavelengths)",
        arrives: "ch09_dispersion",
        idea: "dispersion",
    },
    Later {
        opt: Opt::Wavelengths,
        flag: "--wavelengths",
        value: "N",
        help: "wavelengths per ray with --dispersion spectral (1..=1024)",
        arrives: "ch09_dispersion",
        idea: "dispersion",
    },
    Later {
        opt: Opt::Material,
        flag: "--material",
        value: "NAME",
        help: "what the prism or the ball is made of: sf11, bk7, bk7-cauchy, fused-silica, diamond, water",
        arrives: "ch09_dispersion",
        idea: "dispersion",
    },
    Later {
        opt: Opt::Sampler,
        flag: "--sampler",
        value: "NAME",
        help: "where a pixel's rays go: center, grid, jitter, random, r2, halton, sobol",
        arrives: "ch10_sampling",
        idea: "sampling",
    },
    Later {
        opt: Opt::Seed,
        flag: "--seed",
        value: "N",
        help: "another, equally good, set of random points (0..=2^64-1)",
        arrives: "ch10_sampling",
        idea: "sampling",
    },
    Later {
        opt: Opt::LightSamples,
        flag: "--light-samples",
        value: "N",
        help: "points of each area light a hit is lit from (1..=4096)",
        arrives: "ch10_sampling",
        idea: "sampling",
    },
    Later {
        opt: Opt::Aperture,
        flag: "--aperture",
        value: "A",
        help: "the lens opening's diameter, scene units (0 = a pinhole; at most 2F)",
        arrives: "ch10_sampling",
        idea: "sampling",
    },
    Later {
        opt: Opt::FocusDistance,
        flag: "--focus-distance",
        value: "F",
        help: "distance along the view at which the lens is in focus (> 0)",
        arrives: "ch10_sampling",
        idea: "sampling",
    },
    Later {
        opt: Opt::Adaptive,
        flag: "--adaptive",
        value: "T",
        help: "Whitted's adaptive supersampling: split where corners differ by more than T (0 < T <= 1)",
        arrives: "ch10_sampling",
        idea: "sampling",
    },
    Later {
        opt: Opt::MaxLevel,
        flag: "--max-level",
        value: "N",
        help: "the deepest split with --adaptive (0..=8)",
        arrives: "ch10_sampling",
        idea: "sampling",
    },
    Later {
        opt: Opt::Filter,
        flag: "--filter",
        value: "F",
        help: "how a pixel's rays are weighted: box (its own square), tent (2 × 2 pixels)",
        arrives: "ch10_sampling",
        idea: "sampling",
    },
    Later {
        opt: Opt::Faithful,
        flag: "--faithful",
        value: "",
        help: "the card's own choices: C's rand(), a square lens, bytes that wrap past 255",
        arrives: "ch11_card",
        idea: "the business card",
    },
    Later {
        opt: Opt::Model,
        flag: "--model",
        value: "M",
        help: "the illumination model: paper (Whitted 1980; --offset fixed), workbook (Fresnel; --offset bound)",
        arrives: "ch12_whitted1980",
        idea: "Whitted's 1980 model",
    },
];

impl Later {
    /// This option's default under `settings`, as `--help` shows it.
    pub(super) fn default_in(&self, settings: &TraceSettings) -> String {
        match self.opt {
            Opt::Offset => settings.offset.name().to_string(),
            Opt::MaxDepth => settings.max_depth.to_string(),
            Opt::Fresnel => settings.fresnel.name().to_string(),
            Opt::MinWeight => settings.min_weight.to_string(),
            Opt::MaterialStop => if settings.material_stop { "on" } else { "off" }.to_string(),
            Opt::Bvh => settings.bvh.map_or("none", |k| k.name()).to_string(),
            Opt::Count => crate::scenes::SPHERES.to_string(),
            Opt::Mesh => "an icosphere of 1280 triangles".to_string(),
            Opt::Dispersion => settings.dispersion.name().to_string(),
            Opt::Wavelengths => match settings.dispersion {
                Dispersion::Spectral(n) => n.to_string(),
                _ => DEFAULT_WAVELENGTHS.to_string(),
            },
            Opt::Material => "sf11".to_string(),
            Opt::Sampler => settings.sampling.sampler.name().to_string(),
            Opt::Seed => settings.sampling.seed.to_string(),
            Opt::LightSamples => settings.light_samples.to_string(),
            Opt::Aperture => settings.sampling.lens.aperture.to_string(),
            Opt::FocusDistance => settings.sampling.lens.focus_distance.to_string(),
            Opt::Adaptive => "off".to_string(),
            Opt::MaxLevel => DEFAULT_MAX_LEVEL.to_string(),
            Opt::Filter => settings.sampling.filter.name().to_string(),
            Opt::Faithful => "off: the workbook's samplers, lens and sRGB".to_string(),
            Opt::Model => settings.model.name().to_string(),
        }
    }
}

/// Sets what a later option (`name`, with `value`) asks for in `o`: its settings, or (for
/// chapter 8's `--count` and `--mesh`) what its scene is built from.
pub(super) fn apply(o: &mut Options, name: &str, value: String) -> Result<(), String> {
    let s = &mut o.settings;
    match name {
        "--offset" => {
            s.offset = choice(
                name,
                &value,
                &[
                    ("bound", OffsetPolicy::ErrorBound),
                    ("fixed", OffsetPolicy::FixedTMin(FIXED_T_MIN)),
                    ("none", OffsetPolicy::None),
                ],
            )?
        }
        "--max-depth" => s.max_depth = in_range(name, &value, 0, u64::from(MAX_DEPTH))? as u32,
        "--fresnel" => {
            s.fresnel = choice(
                name,
                &value,
                &[("exact", Fresnel::Exact), ("schlick", Fresnel::Schlick)],
            )?
        }
        "--material-stop" => {
            s.material_stop = choice(name, &value, &[("on", true), ("off", false)])?
        }
        "--bvh" => {
            s.bvh = Some(choice(
                name,
                &value,
                &[
                    ("sah", BvhKind::Sah),
                    ("midpoint", BvhKind::Midpoint),
                    ("none", BvhKind::None),
                ],
            )?)
        }
        "--dispersion" => {
            // Spectral keeps the chapter's number of wavelengths, or takes the default.
            let spectral = match s.dispersion {
                Dispersion::Spectral(n) => Dispersion::Spectral(n),
                _ => Dispersion::Spectral(DEFAULT_WAVELENGTHS),
            };
            s.dispersion = choice(
                name,
                &value,
                &[
                    ("off", Dispersion::Off),
                    ("rgb", Dispersion::Rgb),
                    ("spectral", spectral),
                ],
            )?
        }
        "--wavelengths" => {
            o.wavelengths = Some(in_range(name, &value, 1, u64::from(MAX_WAVELENGTHS))? as u32)
        }
        "--material" => o.scene_args.medium = Some(dispersion::medium(&value)?),
        "--sampler" => {
            let choices: Vec<(&str, Sampler)> = SAMPLERS.iter().map(|&k| (k.name(), k)).collect();
            s.sampling.sampler = choice(name, &value, &choices)?
        }
        "--seed" => s.sampling.seed = number(name, &value, "a whole number from 0 to 2^64-1")?,
        "--light-samples" => {
            s.light_samples = in_range(name, &value, 1, u64::from(MAX_LIGHT_SAMPLES))? as u32
        }
        // Whether the lens is one the tracer can use is `Lens::check`'s to say, once every
        // option is read (the two depend on each other).
        "--aperture" => s.sampling.lens.aperture = number(name, &value, "a number of 0 or more")?,
        "--focus-distance" => {
            s.sampling.lens.focus_distance = number(name, &value, "a positive number")?
        }
        "--adaptive" => {
            let t: f32 = number(name, &value, "a number in (0, 1]")?;
            if !(t > 0.0 && t <= 1.0) {
                return Err(format!("{name} expects a number in (0, 1], got {value}"));
            }
            o.adaptive = Some(t);
        }
        "--filter" => {
            s.sampling.filter = choice(
                name,
                &value,
                &[("box", Filter::Box), ("tent", Filter::Tent)],
            )?
        }
        "--model" => {
            s.model = choice(
                name,
                &value,
                &[("paper", Model::Paper), ("workbook", Model::Workbook)],
            )?
        }
        "--max-level" => {
            o.max_level = Some(in_range(name, &value, 0, u64::from(MAX_LEVEL))? as u32)
        }
        "--count" => {
            o.scene_args.count = Some(in_range(name, &value, 1, u64::from(MAX_COUNT))? as u32)
        }
        "--mesh" => {
            let path = PathBuf::from(&value);
            if !path
                .extension()
                .is_some_and(|e| e.eq_ignore_ascii_case("obj"))
            {
                return Err(format!(
                    "{name} expects a file name ending in .obj, got \"{value}\""
                ));
            }
            o.scene_args.mesh = Some(path);
        }
        _ => {
            let w: f32 = number(name, &value, "a number from 0 to 1")?;
            if !(0.0..=1.0).contains(&w) {
                return Err(format!("{name} expects a number from 0 to 1, got {value}"));
            }
            s.min_weight = w;
        }
    }
    Ok(())
}

/// How many wavelengths `--dispersion spectral` traces when neither the chapter nor
/// `--wavelengths` says.
pub const DEFAULT_WAVELENGTHS: u32 = 16;

/// What needs every option read: `--wavelengths N` sets the number of wavelengths of
/// `--dispersion spectral` (the chapter's mode or the command line's), and is refused with
/// any other mode, which it would not change.
pub(super) fn finish(o: &mut Options) -> Result<(), String> {
    // The lens is the library's to judge (`Lens::check`); the command line names its flags.
    let lens = o.settings.sampling.lens;
    if let Err(reason) = lens.check() {
        return Err(format!(
            "--aperture {} --focus-distance {}: {reason}",
            lens.aperture, lens.focus_distance
        ));
    }
    // Adaptive sampling places its own rays, through a pinhole.
    match (o.adaptive, o.max_level) {
        (None, Some(_)) => return Err("--max-level is used with --adaptive only".to_string()),
        (Some(_), _) if o.spp != 1 => {
            return Err("--adaptive places its own rays: give it without --spp".to_string());
        }
        (Some(_), _) if o.settings.sampling.lens.aperture > 0.0 => {
            return Err(
                "--adaptive traces through a pinhole: give it without --aperture".to_string(),
            );
        }
        _ => {}
    }
    if let Some(n) = o.wavelengths {
        match o.settings.dispersion {
            Dispersion::Spectral(_) => o.settings.dispersion = Dispersion::Spectral(n),
            other => {
                return Err(format!(
                    "--wavelengths is used by --dispersion spectral only, not {}",
                    other.name()
                ));
            }
        }
    }
    Ok(())
}
