//! Line plots for the speed-against-error report, drawn with tiny-skia: labelled axes,
//! linear or log scales, a legend, and the Pareto front marked.

use glam::Vec2;
use tiny_skia::{Color, Pixmap};

use whitted::diagram::{Anchor, Canvas, LABEL_SIZE, Pen, Swatch, palette, trim_number};

/// One series: a name for the legend, its points `(x, y)`, and a colour.
#[derive(Clone, Debug)]
pub struct Series {
    pub name: String,
    pub points: Vec<(f64, f64)>,
    pub color: Color,
}

/// A plot to draw.
#[derive(Clone, Debug)]
pub struct Plot {
    pub title: String,
    pub x_label: String,
    pub y_label: String,
    pub x_log: bool,
    pub y_log: bool,
    pub series: Vec<Series>,
    /// Mark the points no other point beats in both x and y (smaller is better in both).
    pub pareto: bool,
}

/// The colours of successive series.
pub const COLORS: [Color; 5] = [
    palette::BLUE,
    palette::VERMILION,
    palette::GREEN,
    palette::PURPLE,
    palette::ORANGE,
];

/// Indices `(series, point)` of the Pareto front over all series: points for which no other
/// point is at least as good in x and y and better in one (smaller is better in both).
pub fn pareto_front(series: &[Series]) -> Vec<(usize, usize)> {
    let all: Vec<(usize, usize, f64, f64)> = series
        .iter()
        .enumerate()
        .flat_map(|(s, ser)| {
            ser.points
                .iter()
                .enumerate()
                .map(move |(i, &(x, y))| (s, i, x, y))
        })
        .collect();
    let mut front: Vec<(usize, usize, f64, f64)> = all
        .iter()
        .copied()
        .filter(|&(_, _, x, y)| {
            !all.iter()
                .any(|&(_, _, x2, y2)| x2 <= x && y2 <= y && (x2 < x || y2 < y))
        })
        .collect();
    front.sort_by(|a, b| a.2.total_cmp(&b.2));
    front.into_iter().map(|(s, i, _, _)| (s, i)).collect()
}

const AREA: (f32, f32, f32, f32) = (90.0, 70.0, 640.0, 430.0);

fn nice_ticks(lo: f64, hi: f64, log: bool) -> Vec<f64> {
    if log {
        // Powers of ten; with 2 and 5 between them when fewer than three decades show.
        let (a, b) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
        let inside = |t: &f64| *t >= lo * 0.999 && *t <= hi * 1.001;
        let decades: Vec<f64> = (a..=b).map(|e| 10f64.powi(e)).filter(inside).collect();
        if decades.len() >= 3 {
            return decades;
        }
        return (a..=b)
            .flat_map(|e| [1.0, 2.0, 5.0].map(|m| m * 10f64.powi(e)))
            .filter(inside)
            .collect();
    }
    let span = (hi - lo).max(1e-12);
    let step = 10f64.powf((span / 5.0).log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * step)
        .find(|s| span / s <= 6.0)
        .unwrap_or(step);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// Draws the plot as a 900×480 figure.
pub fn draw(plot: &Plot) -> Pixmap {
    let mut canvas = Canvas::with_size(980, 480);
    let title_at = Vec2::new(20.0, 22.0);
    canvas.text_px(&plot.title, 20.0, title_at, Anchor::Left, palette::BLACK);
    let pts: Vec<(f64, f64)> = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    if pts.is_empty() {
        return canvas.into_pixmap();
    }
    let axes = Axes {
        x: range(pts.iter().map(|p| p.0), plot.x_log),
        y: range(pts.iter().map(|p| p.1), plot.y_log),
        x_log: plot.x_log,
        y_log: plot.y_log,
    };
    draw_axes(&mut canvas, &axes, plot);
    for s in &plot.series {
        let line: Vec<Vec2> = s.points.iter().map(|&(x, y)| axes.px(x, y)).collect();
        canvas.polyline_px(&line, Pen::solid(s.color, 2.0), false);
        for &p in &line {
            canvas.dot_px(p, 4.0, s.color, false);
        }
    }
    let mut entries: Vec<(Swatch, String)> = plot
        .series
        .iter()
        .map(|s| (Swatch::Line(Pen::solid(s.color, 2.0)), s.name.clone()))
        .collect();
    if plot.pareto {
        draw_pareto(&mut canvas, &axes, plot);
        entries.push((
            Swatch::Line(Pen::dashed(palette::BLACK, 1.5)),
            "Pareto front (boxed)".into(),
        ));
    }
    let entries: Vec<(Swatch, &str)> = entries
        .iter()
        .map(|(s, t)| (s.clone(), t.as_str()))
        .collect();
    canvas.legend(Vec2::new(660.0, 70.0), &entries);
    canvas.into_pixmap()
}

/// A value on an axis: its log when the axis is logarithmic.
fn scale(v: f64, log: bool) -> f64 {
    if log { v.max(1e-12).log10() } else { v }
}

/// The range an axis shows for `vals`: a factor 1.3 beyond them on a log axis, 8 % on a
/// linear one.
fn range(vals: impl Iterator<Item = f64>, log: bool) -> (f64, f64) {
    let (mut lo, mut hi) = vals.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if log {
        lo = lo.max(1e-12);
        hi = hi.max(lo * 1.5);
        (lo / 1.3, hi * 1.3)
    } else {
        let pad = ((hi - lo) * 0.08).max(1e-9);
        (lo - pad, hi + pad)
    }
}

/// The two axes: the ranges they show and whether each is logarithmic.
struct Axes {
    x: (f64, f64),
    y: (f64, f64),
    x_log: bool,
    y_log: bool,
}

impl Axes {
    /// Where the point `(x, y)` lands on the canvas.
    fn px(&self, x: f64, y: f64) -> Vec2 {
        let (sx0, sx1) = (scale(self.x.0, self.x_log), scale(self.x.1, self.x_log));
        let (sy0, sy1) = (scale(self.y.0, self.y_log), scale(self.y.1, self.y_log));
        let u = (scale(x, self.x_log) - sx0) / (sx1 - sx0);
        let v = (scale(y, self.y_log) - sy0) / (sy1 - sy0);
        Vec2::new(
            AREA.0 + (AREA.2 - AREA.0) * u as f32,
            AREA.3 - (AREA.3 - AREA.1) * v as f32,
        )
    }
}

/// Axes, ticks, grid and the axes' labels.
fn draw_axes(canvas: &mut Canvas, axes: &Axes, plot: &Plot) {
    let axis = Pen::solid(palette::BLACK, 1.5);
    let corner = [
        Vec2::new(AREA.0, AREA.1),
        Vec2::new(AREA.0, AREA.3),
        Vec2::new(AREA.2, AREA.3),
    ];
    canvas.polyline_px(&corner, axis, false);
    let grid = Pen::solid(palette::LIGHT_GREY, 0.8);
    for t in nice_ticks(axes.x.0, axes.x.1, plot.x_log) {
        let p = axes.px(t, axes.y.0);
        canvas.polyline_px(
            &[Vec2::new(p.x, AREA.1), Vec2::new(p.x, AREA.3)],
            grid,
            false,
        );
        let at = Vec2::new(p.x, AREA.3 + 16.0);
        canvas.text_px(
            &trim_number(t as f32),
            14.0,
            at,
            Anchor::Center,
            palette::BLACK,
        );
    }
    for t in nice_ticks(axes.y.0, axes.y.1, plot.y_log) {
        let p = axes.px(axes.x.0, t);
        canvas.polyline_px(
            &[Vec2::new(AREA.0, p.y), Vec2::new(AREA.2, p.y)],
            grid,
            false,
        );
        let at = Vec2::new(AREA.0 - 8.0, p.y);
        canvas.text_px(
            &trim_number(t as f32),
            14.0,
            at,
            Anchor::Right,
            palette::BLACK,
        );
    }
    let scale_note = |log: bool| if log { " (log scale)" } else { "" };
    canvas.text_px(
        &format!("{}{}", plot.x_label, scale_note(plot.x_log)),
        LABEL_SIZE,
        Vec2::new((AREA.0 + AREA.2) / 2.0, AREA.3 + 40.0),
        Anchor::Center,
        palette::BLACK,
    );
    canvas.text_px(
        &format!("{}{}", plot.y_label, scale_note(plot.y_log)),
        LABEL_SIZE,
        Vec2::new(20.0, AREA.1 - 24.0),
        Anchor::Left,
        palette::BLACK,
    );
}

/// The Pareto front: a dashed line through it, each point boxed.
fn draw_pareto(canvas: &mut Canvas, axes: &Axes, plot: &Plot) {
    let front: Vec<Vec2> = pareto_front(&plot.series)
        .into_iter()
        .map(|(s, i)| {
            let (x, y) = plot.series[s].points[i];
            axes.px(x, y)
        })
        .collect();
    canvas.polyline_px(&front, Pen::dashed(palette::BLACK, 1.5), false);
    for &p in &front {
        let square = [
            p + Vec2::new(-7.0, -7.0),
            p + Vec2::new(7.0, -7.0),
            p + Vec2::new(7.0, 7.0),
            p + Vec2::new(-7.0, 7.0),
            p + Vec2::new(-7.0, -7.0),
        ];
        canvas.polyline_px(&square, Pen::solid(palette::BLACK, 1.5), false);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_pareto_front_keeps_only_points_nothing_beats() {
        let s = |points: Vec<(f64, f64)>| Series {
            name: String::new(),
            points,
            color: palette::BLACK,
        };
        // (1, 5) and (2, 2) and (4, 1) are not beaten; (3, 3) is beaten by (2, 2); (5, 5) by all.
        let series = vec![
            s(vec![(1.0, 5.0), (3.0, 3.0), (5.0, 5.0)]),
            s(vec![(2.0, 2.0), (4.0, 1.0)]),
        ];
        assert_eq!(pareto_front(&series), vec![(0, 0), (1, 0), (1, 1)]);
    }
}
