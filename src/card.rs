//! Chapter 11 — Andrew Kensler's business-card ray tracer, rebuilt from the workbook's
//! parts: the scene ([`crate::scenes::card`]) is the workbook's spheres and plane, found by
//! chapter 8's tree; the light is chapter 10's rectangle, the lens chapter 10's; only the
//! shading is the card's own, in [`trace_card`].
//!
//! The card's model, per hit:
//!
//! - one point of the light, jittered over its 1 × 1 square; Lambert's `b = n·l`, set to 0
//!   where the light is behind the surface or a shadow ray to that point is blocked;
//! - the floor: a checker of side 5 (the card scales the point by 0.2 and looks at
//!   `⌈x⌉ + ⌈y⌉`), red `(3, 1, 1)` or white `(3, 3, 3)`, times `0.2·b + 0.1`; no reflection;
//! - a sphere: the highlight `(l·r)^99` where lit, plus half the colour along the mirror
//!   direction `r`, with no limit on depth;
//! - the sky: `(0.7, 0.6, 1)·(1 − d_z)⁴`.
//!
//! A pixel is `13 + Σ 3.5·colour` over its 64 samples, written as bytes without gamma:
//! `13 + 224·mean`. The chapter's default keeps that mapping per sample and averages in
//! linear light ([`display_to_linear`]); `--faithful` makes each pixel the card's way
//! ([`faithful_pixel`]): C's `rand()`, a square lens, the sum in bytes that wrap past 255.

use glam::{DVec2, Vec3};

use crate::bvh::BvhKind;
use crate::camera::Camera;
use crate::intersection::{Hit, Shape};
use crate::offset::OffsetPolicy;
use crate::output::srgb_to_linear;
use crate::random::CRand;
use crate::ray::{Branch, Ray, RayKind, TRange};
use crate::raylog::{LightNote, Terms};
use crate::render::{PixelRule, RowRule, Trace};
use crate::sampling::{Filter, Lens, SampleIndex, Sampler, Sampling};
use crate::scene::Scene;
use crate::scenes::card::{FOCUS, LENS_SIDE};
use crate::shading::reflect;
use crate::tracer::{MAX_DEPTH, TraceSettings, Tracer};

/// The card's own `t_min`: every hit counts for `t > 0.01`.
pub const CARD_T_MIN: f32 = 0.01;

/// Chapter 11's settings: no limit on depth (the card has none; its deepest path is 14
/// bounces, and 1000 stands for none), its 49 spheres in chapter 8's SAH tree, Sobol's
/// points (the pixel, the lens and the first two hits' light points stratified together),
/// and a round lens of the card's square lens's area (`2 · 0.198 / √π` across),
/// focused where the card's is.
pub fn settings() -> TraceSettings {
    TraceSettings {
        max_depth: MAX_DEPTH,
        bvh: Some(BvhKind::Sah),
        sampling: Sampling {
            sampler: Sampler::Sobol,
            seed: 0,
            lens: Lens {
                aperture: 2.0 * LENS_SIDE / std::f32::consts::PI.sqrt(),
                focus_distance: FOCUS,
            },
            filter: Filter::Box,
        },
        ..TraceSettings::DEFAULT
    }
}

/// The floor's colour at `p`: the card's checker on `0.2·p`, red where `⌈x⌉ + ⌈y⌉` is odd.
pub fn checker(p: Vec3) -> Vec3 {
    let q = p * 0.2;
    let odd = (q.x.ceil() + q.y.ceil()) as i64 & 1 == 1;
    if odd {
        Vec3::new(3.0, 1.0, 1.0)
    } else {
        Vec3::splat(3.0)
    }
}

/// Where the card's light points come from: the render's sampler (the workbook's way), or
/// the card's own `rand()` stream under `--faithful`, one per pixel.
pub enum Numbers<'r> {
    Sampler,
    Rand(&'r mut CRand),
}

impl Numbers<'_> {
    /// Two numbers in `[0, 1]` for the light's point at a hit `depth` bounces deep: the
    /// card's own `rand()`, or the render's sampler in dimension `2 + depth` (one dimension
    /// per bounce, so that the bounces do not share points).
    fn light_uniforms(&mut self, tracer: &Tracer, depth: u32) -> DVec2 {
        match self {
            Numbers::Rand(rand) => {
                DVec2::new(f64::from(rand.next_f32()), f64::from(rand.next_f32()))
            }
            Numbers::Sampler => {
                (tracer.settings.sampling.sampler).point(tracer.sample(), 2 + depth)
            }
        }
    }
}

// ANCHOR: trace_card
/// The card's `trace()`: the colour seen along `ray`, in the card's units (a pixel is
/// `13 + 224 × the mean of its samples`); the light's points come from `numbers`.
pub fn trace_card(
    t: &mut Tracer,
    numbers: &mut Numbers,
    ray: &Ray,
    range: TRange,
    branch: Branch,
) -> Vec3 {
    let Some(hit) = t.first_hit_by((ray, range, branch), card_hit) else {
        return t.scene.sky.color(ray.dir());
    };
    // One point of the light, jittered, and Lambert's term towards it: 0 where the light
    // is behind the surface or hidden.
    let light = t.light_point_at(&hit, 0, numbers.light_uniforms(t, branch.depth));
    let l = (light.position - hit.point).normalize();
    let n = hit.normal;
    let n_dot_l = n.dot(l);
    let facing = n_dot_l >= 0.0;
    let shadowed = facing && t.in_shadow(&hit, light.position);
    let r = reflect(-ray.dir(), n);
    let (b, highlight) = card_terms(n_dot_l, shadowed, l.dot(r));
    if let Shape::Plane(_) = t.scene.objects()[hit.object].shape() {
        // The floor: its checker, dimly lit.
        return checker(hit.point) * (0.2 * b + 0.1);
    }
    // A sphere: the highlight, and half of what the mirror direction sees.
    let mirror = (r, RayKind::Reflection, Vec3::splat(0.5));
    Vec3::splat(highlight)
        + t.trace_secondary_with(&hit, mirror, branch, |t, ray, range, child| {
            trace_card(t, numbers, ray, range, child)
        })
}
// ANCHOR_END: trace_card

/// The card's Lambert term `b` and highlight `(l·r)^99` for a light at `n·l` whose shadow
/// ray was `shadowed`, with `r` the mirror direction: both 0 where the light is behind the
/// surface or hidden.
pub fn card_terms(n_dot_l: f32, shadowed: bool, l_dot_r: f32) -> (f32, f32) {
    let b = if n_dot_l >= 0.0 && !shadowed {
        n_dot_l
    } else {
        0.0
    };
    let highlight = if b > 0.0 { l_dot_r.powi(99) } else { 0.0 };
    (b, highlight)
}

/// The card's terms of a noted light point (the ray log's [`Shade`](crate::raylog::Shade)
/// for chapter 11), by [`card_terms`]: `b` as the diffuse term, the highlight as the
/// specular one, `l·r` as the cosine.
pub fn card_note_terms(_: &Scene, _: &Hit, note: &LightNote) -> Terms {
    let r = reflect(note.view, note.normal);
    let l_dot_r = note.to_light.dot(r);
    let (b, highlight) = card_terms(note.n_dot_l, note.shadowed, l_dot_r);
    Terms {
        diffuse: Vec3::splat(b),
        specular: Vec3::splat(highlight),
        r_dot_v: l_dot_r,
    }
}

// ANCHOR: card_hit
/// The card's first hit: like [`Scene::closest_hit`](crate::scene::Scene::closest_hit),
/// except that a sphere counts only from outside. The card takes a sphere's nearer root
/// alone, so a ray that starts inside a sphere (the spheres of "aek" overlap) passes
/// through its wall; the workbook's spheres are hit from inside too (glass needs that),
/// and a mirror ray caught inside one would bounce there to the depth limit.
fn card_hit(scene: &Scene, ray: &Ray, range: TRange) -> Option<Hit> {
    let mut range = range;
    loop {
        let hit = scene.closest_hit(ray, range)?;
        let sphere = matches!(scene.objects()[hit.object].shape(), Shape::Sphere(_));
        let inside_sphere = !hit.front_face && sphere;
        if !inside_sphere {
            return Some(hit);
        }
        // Past that wall, and look again.
        range = range.after(f32::from_bits(hit.t.to_bits() + 1));
    }
}
// ANCHOR_END: card_hit

/// The chapter's `trace()` in the workbook's way: the card's colour of one sample, mapped
/// as the card maps a pixel (`13 + 224·c` of 255) and read as sRGB, so that the render's
/// mean is taken in linear light and written back as sRGB.
pub fn trace(tracer: &mut Tracer, ray: &Ray) -> Vec3 {
    let card = trace_card(
        tracer,
        &mut Numbers::Sampler,
        ray,
        TRange::FORWARD,
        Branch::PRIMARY,
    );
    display_to_linear(card)
}

/// The card's colour `c` of one sample as the linear light whose sRGB code is the card's
/// byte `13 + 224·c`, on the scale 0 to 1.
pub fn display_to_linear(c: Vec3) -> Vec3 {
    ((Vec3::splat(13.0) + 224.0 * c) / 255.0).map(srgb_to_linear)
}

// ANCHOR: faithful_pixel
/// Pixel `(x, y)` the card's way (`--faithful`): C's `rand()` for every random number (in
/// this order: the lens, the point in the pixel, then the light's point at each hit; the
/// card's C++ leaves the order of `+`'s operands and of a constructor's arguments
/// unspecified, so this is one order its source allows, not the only one), a square lens
/// of side 0.198, hits for `t > 0.01`, and the pixel as the card writes it,
/// `13 + 3.5·Σ colour` over 64 samples (`224/n` each for `n`), cut to a byte by dropping
/// all but its low 8 bits, as C's `(int)` and `%c` do: past 255 it wraps.
/// One generator per pixel, seeded by its index, so that any number of threads gives the
/// same bytes (the card runs one through the whole image). A render whose sampling seed is
/// not 0 (a reference that must not share the card's numbers; the command line takes no
/// `--seed` with `--faithful`) seeds each pixel's generator from a hash of both instead.
pub fn faithful_pixel(tracer: &mut Tracer, camera: &Camera, (x, y): (u32, u32), spp: u32) -> Vec3 {
    let index = y * camera.width() + x + 1;
    let mut rand = match tracer.settings.sampling.seed {
        0 => CRand::new(index),
        seed => CRand::new(crate::random::mix(seed ^ u64::from(index) << 32) as u32),
    };
    tracer.settings.offset = OffsetPolicy::FixedTMin(CARD_T_MIN);
    let mut sum = Vec3::splat(13.0);
    for k in 0..spp {
        tracer.set_sample(SampleIndex {
            pixel: (x, y),
            k,
            n: spp,
            seed: tracer.settings.sampling.seed,
        });
        let lens = DVec2::new(f64::from(rand.next_f32()), f64::from(rand.next_f32()));
        let in_pixel = (rand.next_f32(), rand.next_f32());
        let ray = card_ray(camera, (x, y), in_pixel, lens);
        let numbers = &mut Numbers::Rand(&mut rand);
        let c = trace_card(tracer, numbers, &ray, TRange::FORWARD, Branch::PRIMARY);
        sum += (224.0 / spp as f32) * c;
    }
    sum.map(|c| srgb_to_linear(f32::from(wrap_to_byte(c)) / 255.0))
}
// ANCHOR_END: faithful_pixel

/// C's `(int)c` printed with `%c`: the integer part's low 8 bits (300 → 44).
pub fn wrap_to_byte(c: f32) -> u8 {
    (c as i64 & 0xff) as u8
}

/// The card's primary ray for pixel `(x, y)` with `in_pixel` in `[0, 1]²` and the lens
/// point `lens` in `[0, 1]²`: from a point of the square lens of side [`LENS_SIDE`] across
/// the view, towards where the pinhole ray through that point of the pixel meets the plane
/// at distance [`FOCUS`] along the view. The card counts its pixels from the bottom right
/// (`511 − x`, `511 − y` in the workbook's columns and rows) and adds its offsets to those
/// counts, so an offset `u` in the card is `1 − u` here.
pub fn card_ray(camera: &Camera, (x, y): (u32, u32), in_pixel: (f32, f32), lens: DVec2) -> Ray {
    let pinhole = camera.ray_at(x as f32 + 1.0 - in_pixel.0, y as f32 + 1.0 - in_pixel.1);
    let focus = camera.on_plane_of_focus(&pinhole, FOCUS);
    // The card's a points left (−u) and b up (v).
    let (s, t) = ((lens.x - 0.5) as f32, (lens.y - 0.5) as f32);
    let origin = camera.position() + LENS_SIDE * (-s * camera.u() + t * camera.v());
    Ray::from_unit(origin, (focus - origin).normalize())
}

/// The card's own pixels ([`faithful_pixel`]), as a rule the render loop follows.
pub struct Faithful;

impl PixelRule for Faithful {
    fn row(&self) -> Box<dyn RowRule + '_> {
        Box::new(Faithful)
    }
}

impl RowRule for Faithful {
    /// The card's own pixel: its own primary rays and `trace_card`, not the chapter's.
    fn pixel(
        &mut self,
        t: &mut Tracer,
        camera: &Camera,
        _: Trace,
        p: (u32, u32),
        spp: u32,
    ) -> (Vec3, u32) {
        (faithful_pixel(t, camera, p, spp), spp)
    }
}
