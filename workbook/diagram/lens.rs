//! Chapter 10's diagram, part 2: the thin lens seen from the side. The section is the
//! plane through the eye that holds the camera's up vector and the probe pixel's central
//! ray; the lens is the disc of the aperture around the eye, across the view; the plane of
//! focus is where every ray of one pixel point meets its pinhole ray. A bundle of rays
//! through the pixel, made by the renderer's own [`Sampling::primary_ray`] and hit against
//! the scene, is drawn projected onto the section (a lens ray leaves it by at most half the
//! aperture), and the primary rays this run traced for the pixel are drawn over it.

use glam::{Vec2, Vec3};

use super::canvas::Canvas;
use super::kit::{Anchor, Area, Pen, Section, Swatch, THIS_RUN, palette, tint, trim_number};
use crate::intersection::Shape;
use crate::own::figure::Drawing;
use crate::ray::{Ray, RayKind, TRange};
use crate::sampling::{Lens, Sampling};

/// Rays in the bundle.
pub const BUNDLE: u32 = 24;
/// The aperture the bundle shows when the run's is 0 (a pinhole, whose rays all leave the
/// eye): the one the chapter's page suggests trying.
pub const SHOWN_APERTURE: f32 = 0.3;

const BUNDLE_PEN: Pen = Pen::solid(palette::GREY, 1.0);
const TRACED_PEN: Pen = Pen::solid(THIS_RUN, 2.5);
const FOCUS_PEN: Pen = Pen::dashed(palette::GREEN, 2.0);
const LENS_PEN: Pen = Pen::solid(palette::BLACK, 5.0);
/// Planes in grey: a light one (a floor) would vanish on the white.
const FLOOR_PEN: Pen = Pen::solid(palette::GREY, 3.0);
const HIT: tiny_skia::Color = palette::rgb(60, 60, 60);

/// The lens the bundle is drawn with: the run's, or [`SHOWN_APERTURE`] focused where the
/// run's lens would be when the run used a pinhole.
pub fn shown_lens(run: Lens) -> Lens {
    if run.aperture > 0.0 {
        run
    } else {
        Lens {
            aperture: SHOWN_APERTURE,
            ..run
        }
    }
}

/// The bundle: [`BUNDLE`] rays through the probe pixel with the run's sampler and seed and
/// [`shown_lens`], each with the point where it first hits the scene (if it does).
pub fn bundle(d: &Drawing) -> Vec<(Ray, Option<Vec3>)> {
    let sampling = Sampling {
        lens: shown_lens(d.settings.sampling.lens),
        ..d.settings.sampling
    };
    (0..BUNDLE)
        .map(|k| {
            let ray = sampling.primary_ray(d.camera, d.probe(), k, BUNDLE);
            let hit = d.scene.closest_hit(&ray, TRange::FORWARD).map(|h| h.point);
            (ray, hit)
        })
        .collect()
}

/// Draws part 2 into `area`; returns its legend entries.
pub fn draw(canvas: &mut Canvas, d: &Drawing, area: Area) -> Vec<(Swatch, String)> {
    let run = d.settings.sampling.lens;
    let lens = shown_lens(run);
    heading(canvas, d, run, lens, area);
    let camera = d.camera;
    let (x, y) = d.probe();
    let centre = camera.ray_at(x as f32 + 0.5, y as f32 + 0.5);
    // The plane across the camera's right vector u; in it, "up" is the world's up where
    // the camera is level (the camera's own up where it is not), forward is level.
    let up = Section::forward_within(Vec3::Y, camera.u());
    let up = if up.is_finite() { up } else { camera.v() };
    let section = Section {
        origin: camera.position(),
        x: up.cross(camera.u()),
        y: up,
    };
    let rays = bundle(d);
    // Bounds: the eye and its lens, the bundle's ends, the plane of focus on the axis.
    let half = lens.aperture / 2.0;
    let focus = section.project(camera.on_plane_of_focus(&centre, lens.focus_distance));
    let (mut min, mut max) = (Vec2::splat(-half), Vec2::splat(half));
    for p in rays
        .iter()
        .filter_map(|(_, h)| *h)
        .map(|p| section.project(p))
    {
        (min, max) = (min.min(p), max.max(p));
    }
    (min, max) = (min.min(focus), max.max(focus));
    let margin = Vec2::new(0.4, 0.15);
    canvas.set_view(min - margin, max + margin, area);
    let reach = (max - min).length() + 1.0;
    objects(canvas, d, &section, reach);
    let top_y = max.y + margin.y - 20.0 / canvas.scale();
    focus_plane(canvas, d, lens, &section, (reach, top_y));
    rays_drawn(canvas, d, &rays, &section, reach);
    lens_and_spread(canvas, d, lens, &rays, &section);
    canvas.scale_bar();
    canvas.frame(area);
    legend(d, &rays)
}

/// The part's heading: the pixel, and the lens drawn (the run's, or the one shown for a
/// pinhole run).
fn heading(canvas: &mut Canvas, d: &Drawing, run: Lens, lens: Lens, area: Area) {
    let (x, y) = d.probe();
    let what = if run.aperture > 0.0 {
        format!("aperture {}", trim_number(lens.aperture))
    } else {
        format!(
            "this run is a pinhole (aperture 0); drawn with --aperture {}",
            trim_number(lens.aperture)
        )
    };
    canvas.heading(
        &format!("2 · the lens from the side: {BUNDLE} rays through pixel ({x}, {y}), {what}"),
        area.1 - 22.0,
    );
}

/// The scene's objects as the section cuts them: spheres as discs (named inside the view),
/// planes and triangles as lines.
fn objects(canvas: &mut Canvas, d: &Drawing, section: &Section, reach: f32) {
    for object in d.scene.objects() {
        let color = object.material.color;
        match object.shape() {
            Shape::Sphere(s) => {
                if let Some((c, r)) = section.cut_sphere(s.center(), s.radius()) {
                    let outline = Pen::solid(tint(color, 0.0), 2.0);
                    canvas.circle(c, r, Some(tint(color, 0.6)), Some(outline));
                    // Named inside the view: at the point of its cut nearest the view's
                    // centre (the cut may reach far outside the view).
                    let (lo, hi) = canvas.view_bounds();
                    let middle = (lo + hi) * 0.5;
                    let at = c + (middle - c).normalize_or_zero() * r;
                    if at.cmpge(lo).all() && at.cmple(hi).all() {
                        let around = [
                            (Vec2::new(0.0, -16.0), Anchor::Center),
                            (Vec2::new(0.0, 16.0), Anchor::Center),
                            (Vec2::new(-12.0, 0.0), Anchor::Right),
                            (Vec2::new(12.0, 0.0), Anchor::Left),
                        ];
                        canvas.label(&object.name, at, &around, palette::BLACK);
                    }
                }
            }
            Shape::Plane(p) => {
                if let Some((foot, dir)) = section.cut_plane(p.point(), p.normal()) {
                    canvas.line(foot - dir * reach, foot + dir * reach, FLOOR_PEN);
                }
            }
            Shape::Triangle(t) => {
                if let Some((a, b)) = section.cut_triangle(t.corners()) {
                    canvas.line(a, b, Pen::solid(tint(color, 0.0), 2.0));
                }
            }
        }
    }
}

/// The plane of focus, as the section cuts it, named near the top of the view (`top_y`)
/// where the line leaves it.
fn focus_plane(
    canvas: &mut Canvas,
    d: &Drawing,
    lens: Lens,
    section: &Section,
    (reach, top_y): (f32, f32),
) {
    let camera = d.camera;
    let focus_point = camera.position() + lens.focus_distance * camera.w();
    if let Some((foot, dir)) = section.cut_plane(focus_point, camera.w()) {
        canvas.line(foot - dir * reach, foot + dir * reach, FOCUS_PEN);
        let text = format!(
            "plane of focus, {} along the view",
            trim_number(lens.focus_distance)
        );
        let top = foot + dir * ((top_y - foot.y) / dir.y);
        let beside = [
            (Vec2::new(-8.0, 14.0), Anchor::Right),
            (Vec2::new(8.0, 14.0), Anchor::Left),
        ];
        canvas.label(&text, top, &beside, palette::GREEN);
    }
}

/// The bundle, each ray to its hit (or out of the view), the hits, and over them the
/// primary rays this run traced for the pixel.
fn rays_drawn(
    canvas: &mut Canvas,
    d: &Drawing,
    rays: &[(Ray, Option<Vec3>)],
    section: &Section,
    reach: f32,
) {
    let end = |(ray, hit): &(Ray, Option<Vec3>)| section.project(hit.unwrap_or(ray.at(reach)));
    for r in rays {
        canvas.line(section.project(r.0.origin()), end(r), BUNDLE_PEN);
    }
    for r in rays.iter().filter(|r| r.1.is_some()) {
        canvas.dot(end(r), 2.5, HIT);
    }
    if let Some(probe) = d.probes.first() {
        for n in probe
            .log
            .nodes
            .iter()
            .filter(|n| n.kind == RayKind::Primary)
        {
            let stop = n.hit.map_or(n.ray.at(reach), |h| h.point);
            canvas.line(
                section.project(n.ray.origin()),
                section.project(stop),
                TRACED_PEN,
            );
        }
    }
}

/// The lens, its disc across the view seen edge on, and how far the bundle's hits spread:
/// the blur the lens gives a point at that depth.
fn lens_and_spread(
    canvas: &mut Canvas,
    d: &Drawing,
    lens: Lens,
    rays: &[(Ray, Option<Vec3>)],
    section: &Section,
) {
    let camera = d.camera;
    let rim = section.project(camera.position() + lens.aperture / 2.0 * camera.v());
    canvas.line(-rim, rim, LENS_PEN);
    let beside = [
        (Vec2::new(14.0, 0.0), Anchor::Left),
        (Vec2::new(0.0, 20.0), Anchor::Center),
    ];
    canvas.label(
        &format!("lens, {} across", trim_number(lens.aperture)),
        -rim,
        &beside,
        palette::BLACK,
    );
    let hits: Vec<Vec2> = rays
        .iter()
        .filter_map(|r| r.1)
        .map(|p| section.project(p))
        .collect();
    if let (Some(first), true) = (hits.first(), hits.len() > 1) {
        let spread = hits
            .iter()
            .map(|p| (*p - *first).length())
            .fold(0.0, f32::max);
        let far = hits
            .iter()
            .fold(*first, |a, p| if p.x > a.x { *p } else { a });
        let text = format!(
            "{} hits, {} units apart at most",
            hits.len(),
            trim_number(spread)
        );
        let below = [
            (Vec2::new(0.0, 24.0), Anchor::Right),
            (Vec2::new(0.0, -24.0), Anchor::Right),
            (Vec2::new(12.0, 24.0), Anchor::Left),
        ];
        canvas.label(&text, far, &below, HIT);
    }
}

/// The legend entries of what was drawn.
fn legend(d: &Drawing, rays: &[(Ray, Option<Vec3>)]) -> Vec<(Swatch, String)> {
    let hit_any = rays.iter().any(|r| r.1.is_some());
    let traced = d.probes.first().is_some_and(|p| !p.log.nodes.is_empty());
    [
        (
            true,
            Swatch::Line(LENS_PEN),
            "the lens (its disc, edge on)".to_string(),
        ),
        (
            true,
            Swatch::Line(FOCUS_PEN),
            "the plane of focus".to_string(),
        ),
        (
            true,
            Swatch::Line(BUNDLE_PEN),
            format!("{BUNDLE} lens rays through the pixel"),
        ),
        (
            hit_any,
            Swatch::Dot(HIT),
            "where a lens ray hits".to_string(),
        ),
        (
            traced,
            Swatch::Line(TRACED_PEN),
            "a primary ray this run traced".to_string(),
        ),
    ]
    .into_iter()
    .filter(|(drawn, ..)| *drawn)
    .map(|(_, swatch, text)| (swatch, text))
    .collect()
}
