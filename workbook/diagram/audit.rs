//! What a figure's legend says against what the figure drew: entries that name a style never
//! drawn, and ray-coloured styles drawn that no entry shows (the CLI tests check both).

use tiny_skia::Color;

use super::kit::Swatch;

/// The legend entries whose style was never drawn, and the ray-coloured styles drawn that
/// no entry shows (only when there is a legend).
pub(super) fn legend(entries: &[(Swatch, String)], drawn: &[Swatch]) -> (Vec<String>, Vec<String>) {
    let undrawn = (entries.iter())
        .filter(|(swatch, _)| !drawn.iter().any(|d| same_style(swatch, d)))
        .map(|(_, text)| text.clone())
        .collect();
    let mut unexplained: Vec<String> = Vec::new();
    if !entries.is_empty() {
        for d in drawn.iter().filter(|d| in_ray_colour(d)) {
            // An arrow's shaft is drawn as a line: a legend arrow shows it.
            let shaft = |e: &Swatch| match (e, d) {
                (Swatch::Arrow(p), Swatch::Line(q)) => p.color == q.color && p.dashed == q.dashed,
                _ => false,
            };
            let shown = entries.iter().any(|(e, _)| same_style(e, d) || shaft(e));
            let name = describe(d);
            if !shown && !unexplained.contains(&name) {
                unexplained.push(name);
            }
        }
    }
    (undrawn, unexplained)
}

/// Does drawn style `d` show legend entry `entry`? The same colour, and for a line the same
/// dash (a legend line's width may differ from the drawn one's; an arrow's shaft counts as a
/// line). Fills and text-only notes (a pen under half a pixel) always pass.
fn same_style(entry: &Swatch, d: &Swatch) -> bool {
    match (entry, d) {
        (Swatch::Fill(_), _) => true,
        (Swatch::Line(p), _) if p.width < 0.5 => true,
        (Swatch::Line(p), Swatch::Line(q) | Swatch::Arrow(q)) => {
            p.color == q.color && p.dashed == q.dashed
        }
        (Swatch::Arrow(p), Swatch::Arrow(q)) => p.color == q.color && p.dashed == q.dashed,
        (Swatch::Dot(a), Swatch::Dot(b)) => a == b,
        _ => false,
    }
}

/// Is a drawn style in one of the palette's ray colours?
fn in_ray_colour(d: &Swatch) -> bool {
    use super::kit::palette::{BLUE, GREEN, ORANGE, PURPLE, SKY_BLUE, VERMILION};
    let color = match d {
        Swatch::Line(p) | Swatch::Arrow(p) => p.color,
        Swatch::Dot(c) | Swatch::Fill(c) => *c,
    };
    [VERMILION, BLUE, PURPLE, SKY_BLUE, GREEN, ORANGE].contains(&color)
}

/// A drawn style in words, for a test's message.
fn describe(d: &Swatch) -> String {
    let rgb = |c: Color| {
        let u = c.to_color_u8();
        format!("#{:02x}{:02x}{:02x}", u.red(), u.green(), u.blue())
    };
    match d {
        Swatch::Line(p) => format!(
            "{} line {}",
            if p.dashed { "dashed" } else { "solid" },
            rgb(p.color)
        ),
        Swatch::Arrow(p) => format!("arrow {}", rgb(p.color)),
        Swatch::Dot(c) => format!("dot {}", rgb(*c)),
        Swatch::Fill(c) => format!("fill {}", rgb(*c)),
    }
}
