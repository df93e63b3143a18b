//! Chapter 9's diagram: the probe pixel's ray split by wavelength, in the plane of its row —
//! the prism's (or the ball's) section, white light up to the first dispersive surface, then
//! one ray per wavelength in its own colour, and the deviation of each.

use glam::{Vec2, Vec3};
use tiny_skia::{Color, PathBuilder, Rect};

use super::canvas::Canvas;
use super::kit::{Anchor, Area, Pen, Section, Swatch, palette, tint};
use super::probe::probe_only;
use crate::dispersion::spectrum::display_color;
use crate::intersection::Shape;
use crate::own::figure::{Diagram, Drawing, Figure};
use crate::ray::RayKind;
use crate::raylog::RayNode;

const PLOT: Area = (24.0, 56.0, 860.0, 780.0);
/// The plot's background: dark, so that light of every colour shows.
const NIGHT: Color = palette::rgb(18, 18, 24);
/// Labels on the dark plot: light letters (on a dark halo).
const ON_NIGHT: Color = palette::rgb(235, 235, 235);
/// White light, before the split.
const WHITE_LIGHT: Pen = Pen::solid(palette::rgb(235, 235, 235), 2.5);
/// A ray carrying less than this share of what its wavelength brought in is not drawn (the
/// weak reflections inside the glass).
const MIN_SHARE: f32 = 0.2;

/// Draws the probe's rays through the dispersive object it looks at.
pub fn draw(d: &Drawing, title: &str) -> Figure {
    let mut canvas = Canvas::new();
    canvas.set_dark_plot(NIGHT);
    let Some((probe, primary)) = super::probe::probe_and_ray(d.probes) else {
        return canvas.into_figure();
    };
    canvas.title(title);
    let section = Section {
        origin: d.camera.position(),
        x: d.camera.u(),
        y: Section::forward_within(primary.dir(), d.camera.u()),
    };
    let nodes: Vec<&RayNode> = (probe.log.nodes.iter())
        .filter(|n| n.sample == 0 && n.kind != RayKind::Shadow)
        .collect();
    let split_weight = |n: &RayNode| band_root(&probe.log.nodes, n).map(|r| r.weight);
    let drawn: Vec<&RayNode> = (nodes.iter().copied())
        .filter(|n| match split_weight(n) {
            Some(w) => n.weight.max_element() >= MIN_SHARE * w.max_element(),
            None => n.weight.max_element() >= MIN_SHARE,
        })
        .collect();
    // The lamps the section cuts (surfaces that shine by themselves), so that the fan is
    // drawn as far as the slit even when no wavelength hits it.
    let lamps: Vec<Vec3> = (d.scene.objects().iter())
        .filter(|o| o.material.ambient > 1.0)
        .filter_map(|o| match o.shape() {
            Shape::Triangle(t) => section.cut_triangle(t.corners()).map(|_| t.corners()[0]),
            _ => None,
        })
        .collect();
    frame_view(&mut canvas, &section, &drawn, &lamps);
    // The plot's dark background, then the objects' sections, then the rays.
    let (lo, hi) = canvas.view_bounds();
    let corners = [lo, Vec2::new(hi.x, lo.y), hi, Vec2::new(lo.x, hi.y)];
    canvas.polygon(&corners, NIGHT);
    draw_objects(&mut canvas, d, &section);
    let reach = (hi - lo).length() * 2.0;
    for n in &drawn {
        let o = section.project(n.ray.origin());
        let end = match &n.hit {
            Some(h) => section.project(h.point),
            None => section.project(n.ray.at(reach)),
        };
        let pen = match n.wavelength {
            None => WHITE_LIGHT,
            Some(lambda) => Pen::solid(tint(display_color(lambda), 0.0), 1.6),
        };
        let pen = if n.hit.is_none() {
            Pen {
                dashed: true,
                ..pen
            }
        } else {
            pen
        };
        canvas.line(o, end, pen);
    }
    let table = deviations(&probe.log.nodes);
    undeviated(&mut canvas, &section, &probe.log.nodes, &table);
    canvas.frame(PLOT);
    let medium = (probe.log.nodes.iter())
        .filter_map(|n| n.hit)
        .find_map(|h| d.scene.objects()[h.object].material.medium);
    side_panel(&mut canvas, &table, medium);
    canvas.into_figure()
}

/// The way the white ray would have gone on without the glass, dashed from where the
/// split rays leave it, and the range of their deviations from it, labelled.
fn undeviated(
    canvas: &mut Canvas,
    section: &Section,
    nodes: &[RayNode],
    table: &[(f32, Option<f32>)],
) {
    // The first split ray's refracted child: where the first wavelength leaves the glass.
    let split = |p: usize| {
        nodes[p].wavelength.is_some()
            && nodes[p]
                .parent
                .is_some_and(|q| nodes[q].wavelength.is_none())
    };
    let leaving = nodes
        .iter()
        .find(|n| n.sample == 0 && n.kind == RayKind::Refraction && n.parent.is_some_and(split));
    let (Some(out), Some(white)) = (leaving, nodes.first()) else {
        return;
    };
    let angles: Vec<f32> = table.iter().filter_map(|(_, a)| *a).collect();
    let (Some(lo), Some(hi)) = (
        angles.iter().copied().reduce(f32::min),
        angles.iter().copied().reduce(f32::max),
    ) else {
        return;
    };
    let from = section.project(out.ray.origin());
    let (view_lo, view_hi) = canvas.view_bounds();
    let to = section.project(out.ray.origin() + white.ray.dir() * (view_hi - view_lo).length());
    canvas.line(from, to, UNDEVIATED);
    // Named a quarter of the view along the line, or nearer where the line leaves the view
    // sooner (a label whose point is outside the view would be drawn off the figure).
    let dir = (to - from).normalize_or_zero();
    let inside = |p: Vec2| p.cmpge(view_lo).all() && p.cmple(view_hi).all();
    let mut along = 0.25 * (view_hi - view_lo).length();
    for _ in 0..24 {
        if inside(from + dir * along) {
            break;
        }
        along *= 0.5;
    }
    let mid = from + dir * along;
    let text = format!("δ from this line: {lo:.2}° to {hi:.2}°");
    canvas.label(&text, mid, &AROUND, ON_NIGHT);
}

/// The white ray's way on, had there been no glass.
const UNDEVIATED: Pen = Pen::dashed(palette::rgb(150, 150, 150), 1.5);

/// The ray at which `n`'s wavelength was split from white light (`n` itself, or an
/// ancestor); `None` for white light.
fn band_root<'a>(nodes: &'a [RayNode], n: &'a RayNode) -> Option<&'a RayNode> {
    n.wavelength?;
    let mut at = n;
    while let Some(parent) = at.parent.map(|p| &nodes[p]) {
        if parent.wavelength.is_none() {
            return Some(at);
        }
        at = parent;
    }
    Some(at)
}

/// Each split wavelength (sample 0), its index inside the glass and its deviation: the
/// angle from the white ray's direction to the ray that leaves the glass (the split ray's
/// refracted child), in degrees; `None` when it does not leave (total internal reflection).
pub fn deviations(nodes: &[RayNode]) -> Vec<(f32, Option<f32>)> {
    let mut rows = Vec::new();
    for (i, n) in nodes.iter().enumerate() {
        let Some(lambda) = n.wavelength else { continue };
        let Some(parent) = n.parent.map(|p| &nodes[p]) else {
            continue;
        };
        if n.sample != 0 || parent.wavelength.is_some() || n.kind != RayKind::Refraction {
            continue;
        }
        let out = nodes
            .iter()
            .find(|c| c.parent == Some(i) && c.kind == RayKind::Refraction);
        let angle = out.map(|c| {
            let (a, b) = (parent.ray.dir(), c.ray.dir());
            // atan2(|a × b|, a·b): accurate at small angles, unlike acos(a·b).
            a.cross(b).length().atan2(a.dot(b)).to_degrees()
        });
        rows.push((lambda, angle));
    }
    rows
}

/// Frames what the probe's light passes near its first hit: the hit points of the drawn
/// rays and the `lamps` within 10 units of it (a ray that runs on to the far floor would
/// shrink the glass to a dot), and a little of the eye's ray before it.
fn frame_view(canvas: &mut Canvas, section: &Section, drawn: &[&RayNode], lamps: &[Vec3]) {
    let Some(first) = drawn.first().and_then(|n| n.hit) else {
        canvas.set_view(Vec2::new(-1.0, 0.0), Vec2::new(1.0, 10.0), PLOT);
        return;
    };
    let near = |p: Vec3| (p - first.point).length() < 10.0;
    let before = drawn[0].ray.at((first.t - 1.5).max(0.0));
    let (mut min, mut max) = (section.project(before), section.project(before));
    let hits = drawn.iter().filter_map(|n| n.hit.map(|h| h.point));
    for p in hits.chain(lamps.iter().copied()).filter(|&p| near(p)) {
        min = min.min(section.project(p));
        max = max.max(section.project(p));
    }
    let margin = (max - min).max_element() * 0.08 + 0.2;
    canvas.set_view(min - margin, max + margin, PLOT);
    // The eye is far off the figure: say where the white ray comes from.
    // Left of it, where the right would run off the plot; farther left when a ray
    // reflected inside the glass leaves nearby.
    let eye_side = [
        (Vec2::new(-12.0, -14.0), Anchor::Right),
        (Vec2::new(-12.0, 16.0), Anchor::Right),
        (Vec2::new(-110.0, -14.0), Anchor::Right),
        (Vec2::new(-110.0, 16.0), Anchor::Right),
    ];
    let offsets: Vec<(Vec2, Anchor)> = eye_side.into_iter().chain(AROUND).collect();
    canvas.label("from the eye", section.project(before), &offsets, ON_NIGHT);
}

/// Where a label may go around a point, in order of preference.
const AROUND: [(Vec2, Anchor); 6] = [
    (Vec2::new(12.0, -14.0), Anchor::Left),
    (Vec2::new(-12.0, -14.0), Anchor::Right),
    (Vec2::new(12.0, 16.0), Anchor::Left),
    (Vec2::new(-12.0, 16.0), Anchor::Right),
    (Vec2::new(0.0, -22.0), Anchor::Center),
    (Vec2::new(0.0, 24.0), Anchor::Center),
];

/// The objects' sections: spheres as circles, triangles as segments (a prism's outline),
/// each named once (light letters in a dark halo, readable on the dark plot).
fn draw_objects(canvas: &mut Canvas, d: &Drawing, section: &Section) {
    let mut named: Vec<&str> = Vec::new();
    let (lo, hi) = canvas.view_bounds();
    let inside = |p: Vec2| p.cmpge(lo).all() && p.cmple(hi).all();
    for object in d.scene.objects() {
        let glass = object.material.transmission != Vec3::ZERO;
        let color = if glass {
            palette::SKY_BLUE
        } else {
            tint(
                object.material.color * object.material.ambient.max(0.3),
                0.0,
            )
        };
        match object.shape() {
            Shape::Sphere(s) => {
                if let Some((c, r)) = section.cut_sphere(s.center(), s.radius()) {
                    // As a polyline, so that the legend's audit sees the glass's style.
                    let ring: Vec<Vec2> = (0..=96)
                        .map(|k| std::f32::consts::TAU * k as f32 / 96.0)
                        .map(|a| canvas.px(c + r * Vec2::from_angle(a)))
                        .collect();
                    canvas.polyline_px(&ring, Pen::solid(color, 2.0), true);
                    if inside(c + Vec2::new(0.0, r)) && !named.contains(&object.name.as_str()) {
                        named.push(&object.name);
                        canvas.label(&object.name, c + Vec2::new(0.0, r), &AROUND, ON_NIGHT);
                    }
                }
            }
            Shape::Triangle(t) => {
                if let Some((a, b)) = section.cut_triangle(t.corners()) {
                    canvas.line(a, b, Pen::solid(color, if glass { 2.0 } else { 5.0 }));
                    let at = if a.y > b.y { a } else { b };
                    if inside(at) && !named.contains(&object.name.as_str()) {
                        named.push(&object.name);
                        canvas.label(&object.name, at, &AROUND, ON_NIGHT);
                    }
                }
            }
            Shape::Plane(_) => {}
        }
    }
}

/// The table's row height, and the lowest a row may sit (the figure is 800 pixels high).
const ROW: f32 = 26.0;
const FIGURE_BOTTOM: f32 = 784.0;

/// Which of `n` rows a table with room for `fit` lines shows: all of them when they fit;
/// otherwise `fit − 1` evenly spaced ones, the first and the last among them, leaving the
/// last line for saying so.
fn shown_rows(n: usize, fit: usize) -> Vec<usize> {
    if n <= fit {
        return (0..n).collect();
    }
    let m = fit.saturating_sub(1).max(2).min(n);
    (0..m)
        .map(|i| (i * (n - 1) + (m - 1) / 2) / (m - 1))
        .collect()
}

/// The legend and the table of deviations, right of the plot.
fn side_panel(
    canvas: &mut Canvas,
    table: &[(f32, Option<f32>)],
    medium: Option<&crate::dispersion::Medium>,
) {
    // The legend names what was drawn: a wavelength's colour only when the ray split.
    let mut entries = vec![(Swatch::Line(WHITE_LIGHT), "white light")];
    if let Some((first, _)) = table.first() {
        let pen = Pen::solid(tint(display_color(*first), 0.0), 1.6);
        entries.push((Swatch::Line(pen), "one wavelength"));
    }
    entries.push((Swatch::Line(Pen::solid(palette::SKY_BLUE, 2.0)), "glass"));
    if !table.is_empty() {
        entries.push((Swatch::Line(UNDEVIATED), "undeviated way on"));
    }
    canvas.legend(Vec2::new(880.0, 56.0), &entries);
    let x = 884.0;
    let mut y = 218.0;
    if let Some(m) = medium {
        canvas.text_px(m.title, 15.0, Vec2::new(x, y), Anchor::Left, palette::BLACK);
        y += 22.0;
    }
    let note = "δ: white ray to the ray out";
    canvas.text_px(note, 15.0, Vec2::new(x, y), Anchor::Left, palette::GREY);
    y += 30.0;
    let head = "    λ nm      η       δ";
    canvas.text_px(head, 17.0, Vec2::new(x, y), Anchor::Left, palette::BLACK);
    // As many rows as fit above the figure's bottom edge; with more wavelengths than that,
    // an evenly spaced choice of them, first and last included, and a line saying so.
    let fit = ((FIGURE_BOTTOM - y) / ROW) as usize;
    let shown = shown_rows(table.len(), fit);
    for &i in &shown {
        let (lambda, angle) = &table[i];
        y += ROW;
        if let Some(r) = Rect::from_ltrb(x, y - 8.0, x + 22.0, y + 8.0) {
            let swatch = tint(display_color(*lambda), 0.0);
            canvas.fill_px(&PathBuilder::from_rect(r), swatch, false);
        }
        let eta = medium.map_or(String::new(), |m| format!("{:.4}", m.index(*lambda)));
        let text = match angle {
            Some(a) => format!("{lambda:6.1}  {eta}  {a:6.2}°"),
            None => format!("{lambda:6.1}  {eta}  no exit"),
        };
        canvas.text_px(
            &text,
            17.0,
            Vec2::new(x + 32.0, y),
            Anchor::Left,
            palette::BLACK,
        );
    }
    if shown.len() < table.len() {
        y += ROW;
        let more = format!("{} of {} wavelengths shown", shown.len(), table.len());
        canvas.text_px(&more, 15.0, Vec2::new(x, y), Anchor::Left, palette::GREY);
    }
    if table.is_empty() {
        // Two lines: one would run past the figure's edge.
        for (k, note) in [
            "no split: dispersion is off, or",
            "the ray meets no dispersive glass",
        ]
        .iter()
        .enumerate()
        {
            let at = Vec2::new(x, y + 26.0 + 20.0 * k as f32);
            canvas.text_px(note, 15.0, at, Anchor::Left, palette::GREY);
        }
    }
}

/// Chapter 9: the probe pixel's ray split by wavelength, with each wavelength's deviation.
pub const DISPERSION: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| {
        let (x, y) = d.probe();
        let title = format!(
            "{} — pixel ({x}, {y})'s ray, split by wavelength",
            d.heading()
        );
        draw(d, &title)
    },
};
