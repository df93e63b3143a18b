//! The shared options that arrive after chapter 1, in one table: what `--help` says of
//! each, and its default. Which chapter brings each is the course's list
//! ([`crate::course::CHAPTERS`]).

use super::{MAX_DEPTH, choice, in_range, number};
use crate::bvh::BvhKind;
use crate::offset::{FIXED_T_MIN, OffsetPolicy};
use crate::refraction::Fresnel;
use crate::tracer::TraceSettings;

/// A shared option that arrives in a later chapter: a knob of the tracer's settings. A
/// chapter accepts those that have arrived by it, except those it leaves out; the others
/// are refused with a message that says where they arrive (the course's list).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Opt {
    Offset,
    MaxDepth,
    Fresnel,
    MinWeight,
    MaterialStop,
    Bvh,
}

/// What the help and the error messages say about a later option.
pub struct Later {
    pub opt: Opt,
    /// The flag, with the placeholder of its value, as `--help` shows it.
    pub flag: &'static str,
    pub value: &'static str,
    /// One line for `--help`; the default is added from the chapter's settings.
    pub help: &'static str,
}

/// Every option that arrives after chapter 1, in the order `--help` lists them.
pub const LATER: [Later; 6] = [
    Later {
        opt: Opt::Offset,
        flag: "--offset",
        value: "POLICY",
        help: "where rays spawned from a surface start: bound (error bound), fixed (t_min 1e-4), none",
    },
    Later {
        opt: Opt::MaxDepth,
        flag: "--max-depth",
        value: "N",
        help: "deepest recursion (reflections and refractions)",
    },
    Later {
        opt: Opt::Fresnel,
        flag: "--fresnel",
        value: "F",
        help: "how glass splits reflection and refraction: exact, schlick",
    },
    Later {
        opt: Opt::MinWeight,
        flag: "--min-weight",
        value: "W",
        help: "stop a branch when its weight falls below W (0 = never)",
    },
    Later {
        opt: Opt::MaterialStop,
        flag: "--material-stop",
        value: "S",
        help: "on: no ray a material gives no weight; off, to compare",
    },
    Later {
        opt: Opt::Bvh,
        flag: "--bvh",
        value: "KIND",
        help: "the tree over the objects: sah, midpoint, none (test every object)",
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
        }
    }
}

/// Sets what the shared option `opt` (given as `flag`, with `value`) asks for in `s`.
pub(super) fn apply(
    s: &mut TraceSettings,
    opt: Opt,
    flag: &str,
    value: &str,
) -> Result<(), String> {
    match opt {
        Opt::Offset => {
            let policies = [
                ("bound", OffsetPolicy::ErrorBound),
                ("fixed", OffsetPolicy::FixedTMin(FIXED_T_MIN)),
                ("none", OffsetPolicy::None),
            ];
            s.offset = choice(flag, value, &policies)?
        }
        Opt::MaxDepth => s.max_depth = in_range(flag, value, 0, u64::from(MAX_DEPTH))? as u32,
        Opt::Fresnel => {
            s.fresnel = choice(
                flag,
                value,
                &[("exact", Fresnel::Exact), ("schlick", Fresnel::Schlick)],
            )?
        }
        Opt::MinWeight => {
            let w: f32 = number(flag, value, "a number from 0 to 1")?;
            if !(0.0..=1.0).contains(&w) {
                return Err(format!("{flag} expects a number from 0 to 1, got {value}"));
            }
            s.min_weight = w;
        }
        Opt::MaterialStop => {
            s.material_stop = choice(flag, value, &[("on", true), ("off", false)])?
        }
        Opt::Bvh => {
            let kinds = [
                ("sah", BvhKind::Sah),
                ("midpoint", BvhKind::Midpoint),
                ("none", BvhKind::None),
            ];
            s.bvh = Some(choice(flag, value, &kinds)?)
        }
    }
    Ok(())
}
