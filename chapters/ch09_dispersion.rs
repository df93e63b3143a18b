//! Chapter 9 — dispersion: an index of refraction for each wavelength.
//!
//! Read `docs/ch09_dispersion.md`, `src/dispersive.rs`, `src/dispersion/mod.rs` and
//! `src/dispersion/spectrum.rs`. The image is a prism of flint glass fanning a narrow
//! lamp's white light into a spectrum (or, with `--scene ball`, a diamond ball showing
//! fire); the diagram follows one pixel's ray through the prism as it splits by wavelength.
//!
//!     cargo run --bin ch09_dispersion
//!     cargo run --bin ch09_dispersion -- --dispersion rgb
//!     cargo run --bin ch09_dispersion -- --scene ball --material sf11 --wavelengths 32

use std::process::ExitCode;

use whitted::Vec3;
use whitted::app::Chapter;
use whitted::app::SceneFn::FromOptions;
use whitted::cli::{Frame, choice, in_range};
use whitted::diagram;
use whitted::dispersion::{self, DEFAULT_WAVELENGTHS, Dispersion, MAX_WAVELENGTHS, Medium, SF11};
use whitted::dispersive;
use whitted::own::{Own, OwnFlag, Run};
use whitted::ray::Ray;
use whitted::scene::Scene;
use whitted::scenes;
use whitted::tracer::{TraceSettings, Tracer};

/// The chapter, as its binary runs it and the tests read it.
pub fn chapter() -> Chapter<Dispersive> {
    Chapter {
        name: "ch09_dispersion",
        number: 9,
        title: "dispersion: an index of refraction for each wavelength",
        // The prism and the ball, of SF11 flint glass unless --material names another.
        scenes: &[("prism", FromOptions(prism)), ("ball", FromOptions(ball))],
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

/// What chapter 9 brings of its own: the dispersion mode (`--dispersion`, `--wavelengths`)
/// and the medium of its prism or ball (`--material`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dispersive {
    mode: Dispersion,
    /// The chapter's own mode, which the default file names compare with.
    chapter_mode: Dispersion,
    wavelengths: Option<u32>,
    medium: Option<&'static Medium>,
}

impl Dispersive {
    /// Chapter 9's own part with `mode` unless the command line changes it.
    const fn new(mode: Dispersion) -> Dispersive {
        Dispersive {
            mode,
            chapter_mode: mode,
            wavelengths: None,
            medium: None,
        }
    }

    /// What the prism or the ball is made of: SF11 unless `--material` names another.
    fn medium(&self) -> &'static Medium {
        self.medium.unwrap_or(&SF11)
    }
}

const FLAGS: &[OwnFlag<Dispersive>] = &[
    OwnFlag {
        flag: "--dispersion",
        value: "MODE",
        help: "an index per wavelength: off (one index), rgb (three), spectral (--wavelengths)",
        default: |o| o.chapter_mode.name().to_string(),
        set: |o, value| {
            // Spectral keeps the chapter's number of wavelengths, or takes the default.
            let spectral = match o.mode {
                Dispersion::Spectral(n) => Dispersion::Spectral(n),
                _ => Dispersion::Spectral(DEFAULT_WAVELENGTHS),
            };
            let modes = [
                ("off", Dispersion::Off),
                ("rgb", Dispersion::Rgb),
                ("spectral", spectral),
            ];
            o.mode = choice("--dispersion", value, &modes)?;
            Ok(())
        },
    },
    OwnFlag {
        flag: "--wavelengths",
        value: "N",
        help: "wavelengths per ray with --dispersion spectral (1..=1024)",
        default: |o| match o.chapter_mode {
            Dispersion::Spectral(n) => n.to_string(),
            _ => DEFAULT_WAVELENGTHS.to_string(),
        },
        set: |o, value| {
            let n = in_range("--wavelengths", value, 1, u64::from(MAX_WAVELENGTHS))?;
            o.wavelengths = Some(n as u32);
            Ok(())
        },
    },
    OwnFlag {
        flag: "--material",
        value: "NAME",
        help: "what the prism or the ball is made of: sf11, bk7, bk7-cauchy, fused-silica, diamond, water",
        default: |_| "sf11".to_string(),
        set: |o, value| {
            o.medium = Some(dispersion::medium(value)?);
            Ok(())
        },
    },
];

impl Own for Dispersive {
    #[inline]
    fn trace(&self, tracer: &mut Tracer, ray: &Ray) -> Vec3 {
        dispersive::trace(tracer, self.mode, ray)
    }

    fn flags() -> &'static [OwnFlag<Self>] {
        FLAGS
    }

    /// `--wavelengths N` sets the number of wavelengths of `--dispersion spectral` (the
    /// chapter's mode or the command line's), and is refused with any other mode, which it
    /// would not change.
    fn finish(&mut self, _: Run, _: &dyn Fn(&str) -> bool) -> Result<(), String> {
        if let Some(n) = self.wavelengths {
            match self.mode {
                Dispersion::Spectral(_) => self.mode = Dispersion::Spectral(n),
                other => {
                    return Err(format!(
                        "--wavelengths is used by --dispersion spectral only, not {}",
                        other.name()
                    ));
                }
            }
        }
        self.mode.check()
    }

    /// How white light was split, when it was.
    fn json(&self) -> String {
        match self.mode {
            Dispersion::Off => String::new(),
            mode => format!(
                ",\"dispersion\":{{\"mode\":\"{}\",\"rays_per_split\":{}}}",
                mode.name(),
                mode.rays()
            ),
        }
    }

    fn name_parts(&self) -> Vec<String> {
        let mut parts = Vec::new();
        if self.mode != self.chapter_mode {
            parts.push(match (self.mode, self.chapter_mode) {
                (Dispersion::Spectral(n), Dispersion::Spectral(_)) => format!("wavelengths-{n}"),
                (Dispersion::Spectral(n), _) => format!("spectral-{n}"),
                (mode, _) => mode.name().to_string(),
            });
        }
        parts.extend(self.medium.map(|m| m.name.to_string()));
        parts
    }
}

/// Chapter 9's prism, of the medium `--material` names.
fn prism(own: &Dispersive) -> Result<Scene, String> {
    Ok(scenes::dispersion::prism(own.medium()))
}

/// Chapter 9's ball, of the medium `--material` names.
fn ball(own: &Dispersive) -> Result<Scene, String> {
    Ok(scenes::dispersion::ball(own.medium()))
}
