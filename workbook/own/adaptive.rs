//! Chapter 10's adaptive supersampling as a chapter's own options: `--adaptive T` and
//! `--max-level N`, read and checked together, for the chapters that offer it (10 and 12).
//! The rule itself is [`crate::adaptive`]'s.

use super::{OwnFlag, Run, in_range, number};
use crate::adaptive::{Adaptive, MAX_LEVEL};
use crate::render::PixelRule;

/// `--max-level` when `--adaptive` is given alone.
pub const DEFAULT_MAX_LEVEL: u32 = 3;

/// `--adaptive T` and `--max-level N` as read, before they are checked together.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct AdaptiveArgs {
    threshold: Option<f32>,
    max_level: Option<u32>,
    /// The rule, once [`AdaptiveArgs::finish`] has checked the two together.
    rule: Option<Adaptive>,
}

/// A chapter that offers adaptive supersampling (chapters 10 and 12) keeps its
/// [`AdaptiveArgs`] where [`flags`] can reach them.
pub trait WithAdaptive {
    fn adaptive(&mut self) -> &mut AdaptiveArgs;
}

/// The two flags, for a chapter's own table.
pub fn flags<O: WithAdaptive>() -> [OwnFlag<O>; 2] {
    [
        OwnFlag {
            flag: "--adaptive",
            value: "T",
            help: "Whitted's adaptive supersampling: split where corners differ by more than T (0 < T <= 1)",
            default: |_| "off".to_string(),
            set: |o, value| {
                let t: f32 = number("--adaptive", value, "a number in (0, 1]")?;
                if !(t > 0.0 && t <= 1.0) {
                    return Err(format!(
                        "--adaptive expects a number in (0, 1], got {value}"
                    ));
                }
                o.adaptive().threshold = Some(t);
                Ok(())
            },
        },
        OwnFlag {
            flag: "--max-level",
            value: "N",
            help: "the deepest split with --adaptive (0..=8)",
            default: |_| DEFAULT_MAX_LEVEL.to_string(),
            set: |o, value| {
                let n = in_range("--max-level", value, 0, u64::from(MAX_LEVEL))?;
                o.adaptive().max_level = Some(n as u32);
                Ok(())
            },
        },
    ]
}

impl AdaptiveArgs {
    /// Neither flag given.
    pub const OFF: AdaptiveArgs = AdaptiveArgs {
        threshold: None,
        max_level: None,
        rule: None,
    };

    /// Checks the two flags together and against the run: adaptive sampling places its own
    /// rays, through a pinhole.
    pub fn finish(&mut self, run: &Run) -> Result<(), String> {
        match (self.threshold, self.max_level) {
            (None, Some(_)) => Err("--max-level is used with --adaptive only".to_string()),
            (Some(_), _) if run.spp != 1 => {
                Err("--adaptive places its own rays: give it without --spp".to_string())
            }
            (Some(_), _) if run.settings.sampling.lens.aperture > 0.0 => {
                Err("--adaptive traces through a pinhole: give it without --aperture".to_string())
            }
            (Some(threshold), level) => {
                self.rule = Some(Adaptive {
                    threshold,
                    max_level: level.unwrap_or(DEFAULT_MAX_LEVEL),
                });
                Ok(())
            }
            (None, None) => Ok(()),
        }
    }

    /// The rule, when `--adaptive` was given (after [`AdaptiveArgs::finish`]), as the
    /// render loop takes it.
    pub fn pixels(&self) -> Option<&dyn PixelRule> {
        self.rule.as_ref().map(|a| a as &dyn PixelRule)
    }

    /// The default file name's part: `adaptive-0.05-level-3`.
    pub fn name_part(&self) -> Option<String> {
        self.rule
            .map(|a| format!("adaptive-{}-level-{}", a.threshold, a.max_level))
    }
}
