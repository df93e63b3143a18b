//! Chapter 10's diagram, part 3: each area light as the probe pixel's hit sees it. A panel
//! per light looks from the hit towards the light's centre: a direction `d` is drawn at
//! `D·(d·e₁, d·e₂)/(d·e₀)`, where it meets the plane through the light's centre across the
//! view (`e₀` towards the centre, `D` the distance to it, `e₁` level, `e₂` up), so the
//! light appears at its true size in scene units. Every pixel of the panel is a ray from the
//! hit's shadow-ray origin: an object before that plane is painted in its colour, the
//! light in its own. Over it, the point each logged shadow ray aimed at: clear, blocked, or
//! not sent (the light's point is behind the surface).

use glam::{Vec2, Vec3};

use super::canvas::Canvas;
use super::kit::{Anchor, Area, Swatch, palette, tint};
use crate::light::Light;
use crate::own::figure::Drawing;
use crate::ray::{Ray, RayKind, TRange};
use crate::raylog::LightNote;

/// A panel's side, in pixels, and the gap between panels.
const SIDE: f32 = 400.0;
const GAP: f32 = 40.0;
/// At most two panels fit beside the legend.
const PANELS: usize = 2;

const CLEAR: tiny_skia::Color = palette::GREEN;
const BLOCKED: tiny_skia::Color = palette::VERMILION;
const BEHIND: tiny_skia::Color = palette::GREY;
const EMPTY: [u8; 3] = [246, 246, 246];

/// Draws part 3, its panels' tops at `top`; returns its legend entries.
pub fn draw(canvas: &mut Canvas, d: &Drawing, top: f32) -> Vec<(Swatch, String)> {
    let (x, y) = d.probe();
    let Some(probe) = d.probes.first() else {
        return Vec::new();
    };
    let primary = probe
        .log
        .nodes
        .first()
        .filter(|n| n.kind == RayKind::Primary);
    let Some(hit) = primary.and_then(|n| n.hit) else {
        canvas.heading(
            &format!("3 · the lights: pixel ({x}, {y})'s first ray hits nothing"),
            top - 30.0,
        );
        return Vec::new();
    };
    let notes: Vec<&LightNote> = probe.log.lights_at(0).collect();
    let sent = notes.iter().filter(|n| n.n_dot_l > 0.0).count();
    let blocked = notes.iter().filter(|n| n.shadowed).count();
    canvas.heading(
        &format!(
            "3 · the lights as pixel ({x}, {y})'s hit sees them: {blocked} of {sent} shadow rays blocked"
        ),
        top - 30.0,
    );
    // Where the hit's shadow rays start, and from which t (the offset policy's).
    let shadow =
        (probe.log.nodes.iter()).find(|n| n.kind == RayKind::Shadow && n.parent == Some(0));
    let (origin, t_min) = shadow.map_or((hit.point, 1e-4), |s| (s.ray.origin(), s.range.min()));
    let areas = (d.scene.lights.iter().enumerate()).filter(|(_, l)| l.has_area());
    for (panel, (index, light)) in areas.take(PANELS).enumerate() {
        let left = 40.0 + (SIDE + GAP) * panel as f32;
        let at = (hit.point, origin, t_min);
        light_panel(canvas, d, (index, light), &notes, at, (left, top));
    }
    // The legend names the kinds of sample drawn, and only those.
    let lit = notes.iter().any(|n| n.n_dot_l > 0.0 && !n.shadowed);
    let behind = notes.iter().any(|n| n.n_dot_l <= 0.0);
    [
        (
            true,
            Swatch::Fill(LIGHT_FILL),
            "an area light, seen from the hit",
        ),
        (lit, Swatch::Dot(CLEAR), "a light sample the hit sees: lit"),
        (
            blocked > 0,
            Swatch::Dot(BLOCKED),
            "a light sample behind an object",
        ),
        (
            behind,
            Swatch::Dot(BEHIND),
            "a light sample behind the surface: no ray",
        ),
    ]
    .into_iter()
    .filter(|(drawn, ..)| *drawn)
    .map(|(_, swatch, text)| (swatch, text.to_string()))
    .collect()
}

/// One light's panel: its heading (how many of the hit's shadow rays to it were blocked),
/// the light seen from the hit, and each sample's point, lit, blocked or behind the surface.
/// `at` is the hit's point, and where its shadow rays start and from which `t`; the panel
/// is drawn below its heading at `(left, top)`.
fn light_panel(
    canvas: &mut Canvas,
    d: &Drawing,
    (index, light): (usize, &Light),
    notes: &[&LightNote],
    (point, origin, t_min): (Vec3, Vec3, f32),
    (left, top): (f32, f32),
) {
    let area = (left, top + 24.0, left + SIDE, top + 24.0 + SIDE);
    let mine: Vec<&&LightNote> = notes.iter().filter(|n| n.light == index).collect();
    let hidden = mine.iter().filter(|n| n.shadowed).count();
    let aimed = mine.iter().filter(|n| n.n_dot_l > 0.0).count();
    let kind = match light {
        Light::Rect(_) => "a rectangle",
        _ => "a ball",
    };
    let text = if aimed == 0 {
        format!("light {index}, {kind}: behind the surface, no rays")
    } else {
        format!("light {index}, {kind}: {hidden} of {aimed} blocked")
    };
    let at = Vec2::new(left, top + 6.0);
    canvas.reserve(Canvas::text_box(&text, 17.0, at, Anchor::Left));
    canvas.text_px(&text, 17.0, at, Anchor::Left, palette::BLACK);
    let view = View::towards(point, light);
    draw_panel(canvas, d, &view, light, (origin, t_min), area);
    for note in mine {
        let color = if note.n_dot_l <= 0.0 {
            BEHIND
        } else if note.shadowed {
            BLOCKED
        } else {
            CLEAR
        };
        canvas.dot(view.place(note.to_light), 5.0, color);
    }
    canvas.frame(area);
}

/// The light's own colour in the panel.
const LIGHT_FILL: tiny_skia::Color = palette::rgb(255, 222, 120);

/// A view from `from` (the hit point, where the shading aimed its samples from) towards a light's centre: the frame `e₀, e₁, e₂` and the distance
/// `D` to the centre.
struct View {
    from: Vec3,
    e: [Vec3; 3],
    distance: f32,
}

impl View {
    fn towards(origin: Vec3, light: &Light) -> View {
        let to = light.position() - origin;
        let e0 = to.normalize();
        let level = e0.cross(Vec3::Y);
        let e1 = if level.length() > 1e-3 {
            level.normalize()
        } else {
            e0.any_orthonormal_vector()
        };
        View {
            from: origin,
            e: [e0, e1, e1.cross(e0)],
            distance: to.length(),
        }
    }

    /// Where the direction `d` meets the plane through the light's centre across the view.
    fn place(&self, d: Vec3) -> Vec2 {
        let [e0, e1, e2] = self.e;
        Vec2::new(d.dot(e1), d.dot(e2)) * (self.distance / d.dot(e0))
    }

    /// The direction drawn at `p`.
    fn direction(&self, p: Vec2) -> Vec3 {
        let [e0, e1, e2] = self.e;
        (e0 + (p.x * e1 + p.y * e2) / self.distance).normalize()
    }
}

/// The panel's picture: each pixel a ray from the hit, painted with what it meets first
/// before the light's plane, or with the light.
fn draw_panel(
    canvas: &mut Canvas,
    d: &Drawing,
    view: &View,
    light: &Light,
    (origin, t_min): (Vec3, f32),
    area: Area,
) {
    // The light's outline in the panel, and a view 1.8 times as wide around it.
    let outline: Vec<Vec2> = match light {
        Light::Rect(r) => [Vec3::ZERO, r.u, r.u + r.v, r.v]
            .map(|c| view.place(r.corner + c - view.from))
            .to_vec(),
        Light::Sphere(s) => (0..64)
            .map(|i| {
                let a = i as f32 / 64.0 * std::f32::consts::TAU;
                let (s1, c1) = a.sin_cos();
                let p = s.center + s.radius * (c1 * view.e[1] + s1 * view.e[2]);
                view.place(p - view.from)
            })
            .collect(),
        Light::Point(p) => vec![view.place(p.position - view.from)],
    };
    let (min, max) = outline.iter().fold(
        (Vec2::splat(f32::MAX), Vec2::splat(f32::MIN)),
        |(a, b), p| (a.min(*p), b.max(*p)),
    );
    let half = ((max - min) * 0.5).max_element().max(0.1) * 1.8;
    let c = (min + max) * 0.5;
    canvas.set_view(c - Vec2::splat(half), c + Vec2::splat(half), area);
    let (lo, hi) = canvas.view_bounds();
    let (w, h) = ((area.2 - area.0) as u32, (area.3 - area.1) as u32);
    let color = |c: Vec3| {
        let t = tint(c, 0.35);
        [t.red(), t.green(), t.blue()].map(|x| (x * 255.0).round() as u8)
    };
    let light_rgb = [LIGHT_FILL.red(), LIGHT_FILL.green(), LIGHT_FILL.blue()]
        .map(|x| (x * 255.0).round() as u8);
    let mut rgb = Vec::with_capacity((w * h * 3) as usize);
    for j in 0..h {
        for i in 0..w {
            let p = Vec2::new(
                lo.x + (i as f32 + 0.5) / w as f32 * (hi.x - lo.x),
                hi.y - (j as f32 + 0.5) / h as f32 * (hi.y - lo.y),
            );
            let dir = view.direction(p);
            let ray = Ray::from_unit(origin, dir);
            // As far as the plane through the light's centre across the view.
            let reach = view.distance / dir.dot(view.e[0]);
            let range = TRange::between(t_min, reach);
            let pixel = match d.scene.closest_hit(&ray, range) {
                Some(hit) => color(d.scene.objects()[hit.object].material.color),
                None if on_light(light, &ray, p) => light_rgb,
                None => EMPTY,
            };
            rgb.extend(pixel);
        }
    }
    canvas.blit_rgb(area.0 as u32, area.1 as u32, w, h, &rgb);
}

/// Whether the ray drawn at `p` meets the light's samples' surface: for a ball, the disc of
/// its radius across the view (where [`Light::point`] puts its points); for a rectangle,
/// the rectangle.
fn on_light(light: &Light, ray: &Ray, p: Vec2) -> bool {
    match light {
        Light::Sphere(s) => p.length() <= s.radius,
        Light::Rect(r) => {
            let n = r.u.cross(r.v);
            let t = (r.corner - ray.origin()).dot(n) / ray.dir().dot(n);
            if !(t > 0.0) {
                return false;
            }
            let q = ray.at(t) - r.corner;
            let (a, b) = (
                q.dot(r.u) / r.u.length_squared(),
                q.dot(r.v) / r.v.length_squared(),
            );
            (0.0..=1.0).contains(&a) && (0.0..=1.0).contains(&b)
        }
        Light::Point(_) => false,
    }
}
