//! Chapter 9's `trace()`: chapter 6's, with one case more. At the first surface on a white
//! ray's path whose index depends on the wavelength, [`trace_dispersed`] splits the
//! refracted light into one ray per band of the [`Dispersion`] mode, each carrying its
//! wavelength from then on; a ray of one wavelength refracts with the material's index at
//! that wavelength ([`Tracer::split`]) and never splits again, so chapter 6's `trace()`
//! follows it.
//!
//! Also here: what chapter 9 brings of its own to the shared runner ([`Dispersive`]): the
//! mode and the number of wavelengths (`--dispersion`, `--wavelengths`), and what the
//! prism or the ball is made of (`--material`).

use glam::Vec3;

use super::{Dispersion, MAX_WAVELENGTHS, Medium, SF11, jitter};
use crate::app::{Own, OwnFlag};
use crate::cli::{Options, choice, in_range};
use crate::intersection::Hit;
use crate::ray::{Branch, Ray, RayKind, TRange};
use crate::refraction::Split;
use crate::scene::Scene;
use crate::shading::reflect;
use crate::tracer::Tracer;

/// Chapter 9's `trace()` for a primary ray under dispersion `mode`.
pub fn trace(tracer: &mut Tracer, mode: Dispersion, ray: &Ray) -> Vec3 {
    match mode {
        // Nothing splits: chapter 6's trace.
        Dispersion::Off => tracer.trace_primary(ray),
        _ => trace_white(tracer, mode, ray, TRange::FORWARD, Branch::PRIMARY),
    }
}

/// The colour seen along the white ray `ray`: chapter 6's `trace()`, except that at glass
/// whose index depends on the wavelength the refracted light splits.
pub fn trace_white(
    t: &mut Tracer,
    mode: Dispersion,
    ray: &Ray,
    range: TRange,
    branch: Branch,
) -> Vec3 {
    let hit = t.scene.closest_hit(ray, range);
    t.log.ray(branch, ray, range, hit.as_ref());
    let Some(hit) = hit else {
        return t.scene.sky.color(ray.dir);
    };
    let color = t.direct_illumination(&hit, -ray.dir);
    if disperses(t, &hit) {
        return color + trace_dispersed(t, mode, &hit, ray, branch);
    }
    // Elsewhere chapter 6's split, with both rays still white.
    let Split {
        k_r,
        k_t,
        refracted,
    } = t.split(&hit, ray.dir, None);
    let reflected = reflect(-ray.dir, hit.facing_normal());
    let mut color = color + white(t, mode, &hit, reflected, branch, RayKind::Reflection, k_r);
    if let Some(refracted) = refracted {
        color += white(t, mode, &hit, refracted, branch, RayKind::Refraction, k_t);
    }
    color
}

/// Chapter 6's `trace_secondary` for a ray that stays white: the same three ways to stop,
/// and [`trace_white`] for the ray.
fn white(
    t: &mut Tracer,
    mode: Dispersion,
    hit: &Hit,
    dir: Vec3,
    parent: Branch,
    kind: RayKind,
    k: Vec3,
) -> Vec3 {
    if t.settings.material_stop && k == Vec3::ZERO {
        return Vec3::ZERO;
    }
    let child = parent.child(kind, k);
    if let Some(rule) = t.settings.stops(parent.depth, child.weight) {
        t.log.pruned(parent.depth, kind, child.weight, rule);
        return Vec3::ZERO;
    }
    let (ray, range) = crate::offset::spawn_ray(hit, dir, t.settings.offset);
    k * trace_white(t, mode, &ray, range, child)
}

/// Whether the white ray that found `hit` splits there: the surface lets light through
/// with an index that depends on the wavelength.
#[inline]
pub fn disperses(t: &Tracer, hit: &Hit) -> bool {
    t.scene.objects()[hit.object].material.medium.is_some()
}

// ANCHOR: trace_dispersed
/// The reflected and refracted light at `hit`, the first surface on the white ray `ray`'s
/// path whose index depends on the wavelength: one refracted ray for each band of the
/// dispersion mode, with that band's wavelength and weight; one reflected ray, still
/// white, with the bands' reflected shares added up.
pub fn trace_dispersed(
    t: &mut Tracer,
    mode: Dispersion,
    hit: &Hit,
    ray: &Ray,
    branch: Branch,
) -> Vec3 {
    let u = jitter(ray, t.sample().k);
    let band_at = |i| mode.band(i, u);
    // Each band's split: the reflected shares are added into one white ray.
    let mut k_r = Vec3::ZERO;
    for i in 0..mode.rays() {
        let band = band_at(i);
        k_r += band.weight * t.split(hit, ray.dir, Some(band.wavelength)).k_r;
    }
    let mirror = reflect(-ray.dir, hit.facing_normal());
    let mut color = white(t, mode, hit, mirror, branch, RayKind::Reflection, k_r);
    // One refracted ray per band, which keeps its wavelength from here on.
    for i in 0..mode.rays() {
        let band = band_at(i);
        let split = t.split(hit, ray.dir, Some(band.wavelength));
        if let Some(refracted) = split.refracted {
            let parent = branch.with_wavelength(band.wavelength);
            let k_t = band.weight * split.k_t;
            color += t.trace_secondary(hit, refracted, parent, RayKind::Refraction, k_t);
        }
    }
    color
}
// ANCHOR_END: trace_dispersed

/// How many wavelengths `--dispersion spectral` traces when neither the chapter nor
/// `--wavelengths` says.
pub const DEFAULT_WAVELENGTHS: u32 = 16;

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
    pub const fn new(mode: Dispersion) -> Dispersive {
        Dispersive {
            mode,
            chapter_mode: mode,
            wavelengths: None,
            medium: None,
        }
    }

    /// The mode the rays split by.
    pub fn mode(&self) -> Dispersion {
        self.mode
    }

    /// What the prism or the ball is made of: SF11 unless `--material` names another.
    pub fn medium(&self) -> &'static Medium {
        self.medium.unwrap_or(&SF11)
    }

    /// Checks the mode: a number of wavelengths from 1 to [`MAX_WAVELENGTHS`].
    pub fn check(mode: Dispersion) -> Result<(), String> {
        match mode {
            Dispersion::Spectral(n) if !(1..=MAX_WAVELENGTHS).contains(&n) => Err(format!(
                "spectral dispersion with {n} wavelengths: it takes 1 to {MAX_WAVELENGTHS}"
            )),
            _ => Ok(()),
        }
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
            o.medium = Some(super::medium(value)?);
            Ok(())
        },
    },
];

impl Own for Dispersive {
    #[inline]
    fn trace(&self, tracer: &mut Tracer, ray: &Ray) -> Vec3 {
        trace(tracer, self.mode, ray)
    }

    fn flags() -> &'static [OwnFlag<Self>] {
        FLAGS
    }

    /// `--wavelengths N` sets the number of wavelengths of `--dispersion spectral` (the
    /// chapter's mode or the command line's), and is refused with any other mode, which it
    /// would not change.
    fn finish(&mut self, _: &mut Options, _: &str, _: &dyn Fn(&str) -> bool) -> Result<(), String> {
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
        Dispersive::check(self.mode)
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
pub fn prism(own: &Dispersive) -> Result<Scene, String> {
    Ok(crate::scenes::dispersion::prism(own.medium()))
}

/// Chapter 9's ball, of the medium `--material` names.
pub fn ball(own: &Dispersive) -> Result<Scene, String> {
    Ok(crate::scenes::dispersion::ball(own.medium()))
}
