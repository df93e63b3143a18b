//! Chapter 3's diagram: the vectors of the Phong model at the probe pixel's hit.
//!
//! The figure is the plane through the hit point that holds the normal N and the direction
//! to the eye V. L (to each light) and R (its mirror image about N) are drawn projected onto
//! that plane; the angles printed are the true 3-D angles. Beside it, the numbers
//! `direct_illumination` computed, term by term, from its log.

use glam::{Vec2, Vec3};
use tiny_skia::Color;

use super::canvas::Canvas;
use super::kit::{Anchor, Area, LABEL_SIZE, Pen, Section, Swatch, palette, tint};
use super::probe::probe_only;
use crate::intersection::Shape;
use crate::own::figure::{Diagram, Figure};
use crate::raylog::{LightNote, PixelLog, vec3};
use crate::scene::{Object, Scene};

const PLOT: Area = (24.0, 56.0, 720.0, 780.0);

/// A colour per light, in order.
pub fn light_color(index: usize) -> Color {
    [
        palette::ORANGE,
        palette::BLUE,
        palette::PURPLE,
        palette::SKY_BLUE,
    ][index % 4]
}

/// An arc of `radius` pixels around the hit point between the directions `a` and `b`, with
/// `text` placed outside its middle (`offsets` gets the side the middle faces).
fn angle_mark(
    canvas: &mut Canvas,
    (a, b): (Vec2, Vec2),
    radius: f32,
    pen: Pen,
    text: &str,
    offsets: impl Fn(Anchor) -> Vec<(Vec2, Anchor)>,
) {
    let angle = |w: Vec2| w.y.atan2(w.x);
    let (a, b) = (angle(a), angle(b));
    canvas.arc(Vec2::ZERO, radius, a.min(b), a.max(b), pen);
    let mid = 0.5 * (a + b);
    let at = Vec2::new(mid.cos(), mid.sin()) * (radius + 12.0) / canvas.scale();
    let side = if mid.cos() >= 0.0 {
        Anchor::Left
    } else {
        Anchor::Right
    };
    canvas.label(text, at, &offsets(side), pen.color);
}

/// Draws N, L, V and R at the probe's hit, with the numbers of each term beside them.
pub fn draw(scene: &Scene, probes: &[PixelLog]) -> Figure {
    let mut canvas = Canvas::new();
    let title = |p: &PixelLog| {
        format!(
            "ch03 shading — N, L, V and R where pixel ({}, {}) hits",
            p.x, p.y
        )
    };
    let Some((probe, primary, hit)) = super::probe::probe_hit(&mut canvas, probes, title) else {
        return canvas.into_figure();
    };
    let notes: Vec<_> = probe.log.lights_at(0).collect();
    let n = hit.facing_normal();
    let v = -primary.ray.dir();
    let along = v - v.dot(n) * n;
    let x = if along.length() > 1e-4 {
        along.normalize()
    } else {
        n.any_orthonormal_vector()
    };
    let section = Section {
        origin: hit.point,
        x,
        y: n,
    };
    canvas.set_view(Vec2::new(-1.55, -0.7), Vec2::new(1.55, 1.45), PLOT);
    let object = &scene.objects()[hit.object];
    draw_surface(&mut canvas, object, &section);
    // Directions from the hit point, as drawn in the plane of N and V.
    let p = |w: Vec3| section.project(hit.point + w);
    draw_n_and_v(&mut canvas, p(n), p(v));
    for (k, note) in notes.iter().enumerate() {
        draw_light(&mut canvas, k, note, (p(n), p(v)), &p);
    }
    canvas.dot(Vec2::ZERO, 6.0, palette::BLACK);
    canvas.frame(PLOT);
    let lines = numbers(scene, object, hit.t, &notes, probe.color);
    draw_numbers(&mut canvas, &lines);
    canvas.into_figure()
}

/// The surface: the object cut by the plane (or the half-plane below a plane), the tangent
/// line, and the object's name.
fn draw_surface(canvas: &mut Canvas, object: &Object, section: &Section) {
    let color = object.material.color;
    match object.shape() {
        Shape::Sphere(s) => {
            if let Some((c, r)) = section.cut_sphere(s.center(), s.radius()) {
                let outline = Pen::solid(tint(color, 0.0), 2.0);
                canvas.circle(c, r, Some(tint(color, 0.65)), Some(outline));
            }
        }
        Shape::Plane(_) | Shape::Triangle(_) => {
            let below = [
                Vec2::new(-3.0, 0.0),
                Vec2::new(3.0, 0.0),
                Vec2::new(3.0, -3.0),
                Vec2::new(-3.0, -3.0),
            ];
            canvas.polygon(&below, tint(color, 0.65));
        }
    }
    let tangent = Pen::dashed(palette::GREY, 1.5);
    canvas.line(Vec2::new(-3.0, 0.0), Vec2::new(3.0, 0.0), tangent);
    canvas.label(
        &format!("{} (surface)", object.name),
        Vec2::new(1.5, 0.0),
        &[(Vec2::new(-8.0, 18.0), Anchor::Right)],
        palette::BLACK,
    );
}

/// The normal `n` and the direction to the eye `v`, as drawn.
fn draw_n_and_v(canvas: &mut Canvas, n: Vec2, v: Vec2) {
    canvas.arrow(Vec2::ZERO, n, Pen::solid(palette::GREEN, 3.0));
    let above = [(Vec2::new(0.0, -16.0), Anchor::Center)];
    canvas.label("N", n, &above, palette::GREEN);
    canvas.arrow(Vec2::ZERO, v, Pen::solid(palette::BLACK, 3.0));
    let beside = [
        (Vec2::new(10.0, -14.0), Anchor::Left),
        (Vec2::new(-10.0, -14.0), Anchor::Right),
    ];
    canvas.label("V (to the eye)", v, &beside, palette::BLACK);
}

/// The `k`th light's L and, when it is in front, R, with the angles θ (N to L) and α (R to
/// V) that its terms depend on (true 3-D angles). `(n, v)` are N and V as drawn; `p` draws
/// a direction.
fn draw_light(
    canvas: &mut Canvas,
    k: usize,
    note: &LightNote,
    (n, v): (Vec2, Vec2),
    p: &impl Fn(Vec3) -> Vec2,
) {
    let color = light_color(note.light);
    let lit = note.n_dot_l > 0.0;
    let pen = if lit {
        Pen::solid(color, 2.5)
    } else {
        Pen::dashed(palette::GREY, 2.0)
    };
    let l = p(note.to_light);
    canvas.arrow(Vec2::ZERO, l, pen);
    let name = if lit {
        format!("L{}", note.light)
    } else {
        format!("L{} (behind)", note.light)
    };
    let around = [
        (Vec2::new(0.0, -16.0), Anchor::Center),
        (Vec2::new(14.0, 0.0), Anchor::Left),
        (Vec2::new(-14.0, 0.0), Anchor::Right),
    ];
    canvas.label(&name, l, &around, pen.color);
    if !lit {
        return;
    }
    let r = p(crate::shading::reflect(note.to_light, note.normal));
    canvas.arrow(Vec2::ZERO, r, Pen::dashed(color, 2.0));
    let around_r = [
        (Vec2::new(0.0, -16.0), Anchor::Center),
        (Vec2::new(14.0, 0.0), Anchor::Left),
    ];
    canvas.label(&format!("R{}", note.light), r, &around_r, color);
    let theta = note.n_dot_l.clamp(-1.0, 1.0).acos().to_degrees();
    let alpha = note.r_dot_v.clamp(-1.0, 1.0).acos().to_degrees();
    angle_mark(
        canvas,
        (n, l),
        70.0 + 34.0 * k as f32,
        Pen::solid(color, 1.5),
        &format!("θ{} {theta:.1}°", note.light),
        |side| vec![(Vec2::ZERO, side), (Vec2::new(0.0, -18.0), Anchor::Center)],
    );
    angle_mark(
        canvas,
        (r, v),
        150.0 + 34.0 * k as f32,
        Pen::dashed(color, 1.5),
        &format!("α{} {alpha:.1}°", note.light),
        |side| {
            vec![
                (Vec2::ZERO, side),
                (Vec2::new(0.0, 18.0), side),
                (Vec2::new(0.0, -18.0), side),
                (Vec2::new(0.0, 36.0), side),
            ]
        },
    );
}

/// The numbers, term by term, as `direct_illumination` computed them.
fn numbers(
    scene: &Scene,
    object: &Object,
    t: f32,
    notes: &[&LightNote],
    pixel: Vec3,
) -> Vec<(String, Color)> {
    let m = &object.material;
    let mut lines: Vec<(String, Color)> = vec![
        (format!("{}, t = {t:.3}", object.name), palette::BLACK),
        (
            format!(
                "k_a {} k_d {} k_s {} shininess {}",
                m.ambient, m.diffuse, m.specular, m.shininess
            ),
            palette::GREY,
        ),
        (
            format!("ambient {}", vec3(m.ambient * m.color * scene.ambient)),
            palette::BLACK,
        ),
    ];
    for note in notes {
        let color = light_color(note.light);
        let n_dot_l = format!("light {}: n·l = {:.4}", note.light, note.n_dot_l);
        lines.push((n_dot_l, color));
        if note.n_dot_l <= 0.0 {
            lines.push(("  behind the surface: adds 0".into(), palette::GREY));
            continue;
        }
        lines.push((format!("  diffuse  {}", vec3(note.diffuse)), color));
        let power = note.r_dot_v.max(0.0).powf(m.shininess);
        let r_dot_v = format!(
            "  r·v = {:.4}, (r·v){} = {power:.4}",
            note.r_dot_v,
            superscript(m.shininess)
        );
        lines.push((r_dot_v, color));
        lines.push((format!("  specular {}", vec3(note.specular)), color));
    }
    lines.push((format!("pixel    {}", vec3(pixel)), palette::BLACK));
    lines
}

/// The numbers in a column right of the figure, then the legend and a note on projection.
fn draw_numbers(canvas: &mut Canvas, lines: &[(String, Color)]) {
    let x0 = PLOT.2 + 24.0;
    let heading = "what direct_illumination computed";
    canvas.text_px(
        heading,
        LABEL_SIZE,
        Vec2::new(x0, 72.0),
        Anchor::Left,
        palette::BLACK,
    );
    for (i, (text, color)) in lines.iter().enumerate() {
        let at = Vec2::new(x0, 104.0 + 24.0 * i as f32);
        canvas.text_px(text, 15.0, at, Anchor::Left, *color);
    }
    let legend_y = 104.0 + 24.0 * lines.len() as f32 + 20.0;
    canvas.legend(
        Vec2::new(x0, legend_y),
        &[
            (
                Swatch::Arrow(Pen::solid(palette::GREEN, 3.0)),
                "N  normal, facing the eye",
            ),
            (
                Swatch::Arrow(Pen::solid(palette::BLACK, 3.0)),
                "V  to the eye",
            ),
            (
                Swatch::Arrow(Pen::solid(light_color(0), 2.5)),
                "L  to a light",
            ),
            (
                Swatch::Arrow(Pen::dashed(light_color(0), 2.0)),
                "R  = 2(N·L)N − L",
            ),
            (
                Swatch::Line(Pen::dashed(palette::GREY, 1.5)),
                "tangent plane",
            ),
        ],
    );
    for (text, y) in [
        ("L and R are projected onto the plane", 760.0),
        ("of N and V; the angles are true 3-D ones.", 780.0),
    ] {
        canvas.text_px(text, 14.0, Vec2::new(x0, y), Anchor::Left, palette::GREY);
    }
}

/// A whole exponent in superscript digits (`60` → `⁶⁰`), as the pages write powers; any
/// other value keeps a caret.
fn superscript(power: f32) -> String {
    if power.fract() != 0.0 || !(0.0..1e6).contains(&power) {
        return format!("^{power}");
    }
    const DIGITS: [char; 10] = ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'];
    format!("{power}")
        .chars()
        .map(|d| d.to_digit(10).map_or(d, |k| DIGITS[k as usize]))
        .collect()
}

/// Chapter 3: N, L, V and R at the probe's hit.
pub const VECTORS: Diagram = Diagram {
    pixels: probe_only,
    draw: |d| draw(d.scene, d.probes),
};

#[cfg(test)]
mod tests {
    use super::superscript;

    #[test]
    fn whole_powers_are_written_as_superscripts() {
        assert_eq!(superscript(60.0), "⁶⁰", "the ch03 panel writes (r·v)⁶⁰");
        assert_eq!(superscript(200.0), "²⁰⁰", "shininess 200 is written ²⁰⁰");
        assert_eq!(
            superscript(2.5),
            "^2.5",
            "a fractional power keeps the caret"
        );
    }
}
