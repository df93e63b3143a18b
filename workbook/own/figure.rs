//! What a chapter's diagram is, as the chapter interface names it: which pixels' rays it
//! needs and how it is drawn ([`Diagram`]), what it is drawn from ([`Drawing`]) and what
//! it gives ([`Figure`]). The drawings themselves are [`crate::diagram`]'s.

use tiny_skia::Pixmap;

use crate::camera::Camera;
use crate::raylog::PixelLog;
use crate::scene::Scene;
use crate::tracer::TraceSettings;

/// A pixel `(x, y)` of the image.
pub type Pixel = (u32, u32);

/// A ray diagram a chapter can draw: which pixels' rays it needs, and how it draws them.
/// Each chapter names one of the constants below (its `diagram`), so a new diagram costs a
/// function and a constant, not a `match` arm per chapter.
#[derive(Clone, Copy)]
pub struct Diagram {
    /// The pixels whose rays are logged besides the probe (which is always logged, first).
    pub pixels: fn(&Scene, &Camera, Pixel) -> Vec<Pixel>,
    /// Draws the diagram from the logs.
    pub draw: fn(&Drawing) -> Figure,
}

/// What a diagram is drawn from: the chapter that draws it, its scene and camera, and the
/// logs of the pixels it asked for (the probe first).
pub struct Drawing<'a> {
    /// The chapter binary's name, e.g. `ch05_reflection`.
    pub chapter: &'a str,
    pub scene: &'a Scene,
    pub camera: &'a Camera,
    /// The settings the rays were traced with.
    pub settings: &'a TraceSettings,
    pub probes: &'a [PixelLog],
}

impl Drawing<'_> {
    /// The chapter as a title starts: `ch05 reflection`.
    pub fn heading(&self) -> String {
        self.chapter.replacen('_', " ", 1)
    }

    /// The probe pixel, `(0, 0)` when nothing was logged.
    pub fn probe(&self) -> (u32, u32) {
        self.probes.first().map_or((0, 0), |p| (p.x, p.y))
    }
}

/// A finished diagram, and how many of its labels found no clear spot.
pub struct Figure {
    pub pixmap: Pixmap,
    /// Labels that sit on another label, a reserved area (title, legend) or a dot: text on
    /// text, which no halo makes readable.
    pub labels_on_marks: usize,
    /// Labels with a line through them (their white halo keeps the letters readable).
    pub labels_on_lines: usize,
    /// Legend entries whose style (line or arrow colour and dash, dot colour) appears
    /// nowhere in the drawing: a legend that explains what is not there. Fills (which stand
    /// for objects of any colour) and text-only notes are not checked.
    pub legend_undrawn: Vec<String>,
    /// Styles drawn in one of the palette's ray colours (vermilion, blue, purple, sky
    /// blue, green, orange) that no legend entry shows, when the figure has a legend.
    pub unexplained: Vec<String>,
    /// Texts placed (not labels, which are kept inside their view) that run past the
    /// figure's edge, and are cut: a table longer than the figure, say.
    pub texts_cut: usize,
}
