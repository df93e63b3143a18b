//! Line plots for the speed-against-error report, drawn with tiny-skia: labelled axes,
//! linear or log scales, a legend, and the Pareto front marked.

use glam::Vec2;
use tiny_skia::{Color, Pixmap};

use crate::diagram::{Anchor, Canvas, LABEL_SIZE, Pen, Swatch, palette, trim_number};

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
    canvas.text_px(
        &plot.title,
        20.0,
        Vec2::new(20.0, 22.0),
        Anchor::Left,
        palette::BLACK,
    );
    let pts: Vec<(f64, f64)> = plot
        .series
        .iter()
        .flat_map(|s| s.points.iter().copied())
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    if pts.is_empty() {
        return canvas.into_pixmap();
    }
    let scale = |v: f64, log: bool| if log { v.max(1e-12).log10() } else { v };
    let range = |vals: Vec<f64>, log: bool| {
        let (mut lo, mut hi) = vals
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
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
    };
    let (x0, x1) = range(pts.iter().map(|p| p.0).collect(), plot.x_log);
    let (y0, y1) = range(pts.iter().map(|p| p.1).collect(), plot.y_log);
    let (sx0, sx1, sy0, sy1) = (
        scale(x0, plot.x_log),
        scale(x1, plot.x_log),
        scale(y0, plot.y_log),
        scale(y1, plot.y_log),
    );
    let to_px = |x: f64, y: f64| {
        let u = (scale(x, plot.x_log) - sx0) / (sx1 - sx0);
        let v = (scale(y, plot.y_log) - sy0) / (sy1 - sy0);
        Vec2::new(
            AREA.0 + (AREA.2 - AREA.0) * u as f32,
            AREA.3 - (AREA.3 - AREA.1) * v as f32,
        )
    };
    // Axes, ticks and grid.
    let axis = Pen::solid(palette::BLACK, 1.5);
    canvas.polyline_px(
        &[
            Vec2::new(AREA.0, AREA.1),
            Vec2::new(AREA.0, AREA.3),
            Vec2::new(AREA.2, AREA.3),
        ],
        axis,
        false,
    );
    for t in nice_ticks(x0, x1, plot.x_log) {
        let p = to_px(t, y0);
        canvas.polyline_px(
            &[Vec2::new(p.x, AREA.1), Vec2::new(p.x, AREA.3)],
            Pen::solid(palette::LIGHT_GREY, 0.8),
            false,
        );
        canvas.text_px(
            &trim_number(t as f32),
            14.0,
            Vec2::new(p.x, AREA.3 + 16.0),
            Anchor::Center,
            palette::BLACK,
        );
    }
    for t in nice_ticks(y0, y1, plot.y_log) {
        let p = to_px(x0, t);
        canvas.polyline_px(
            &[Vec2::new(AREA.0, p.y), Vec2::new(AREA.2, p.y)],
            Pen::solid(palette::LIGHT_GREY, 0.8),
            false,
        );
        canvas.text_px(
            &trim_number(t as f32),
            14.0,
            Vec2::new(AREA.0 - 8.0, p.y),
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
    // Series.
    for s in &plot.series {
        let line: Vec<Vec2> = s.points.iter().map(|&(x, y)| to_px(x, y)).collect();
        canvas.polyline_px(&line, Pen::solid(s.color, 2.0), false);
        for &p in &line {
            canvas.dot_px(p, 4.0, s.color, false);
        }
    }
    // The Pareto front.
    let mut entries: Vec<(Swatch, String)> = plot
        .series
        .iter()
        .map(|s| (Swatch::Line(Pen::solid(s.color, 2.0)), s.name.clone()))
        .collect();
    if plot.pareto {
        let front: Vec<Vec2> = pareto_front(&plot.series)
            .into_iter()
            .map(|(s, i)| {
                let (x, y) = plot.series[s].points[i];
                to_px(x, y)
            })
            .collect();
        canvas.polyline_px(&front, Pen::dashed(palette::BLACK, 1.5), false);
        for &p in &front {
            canvas.polyline_px(
                &[
                    p + Vec2::new(-7.0, -7.0),
                    p + Vec2::new(7.0, -7.0),
                    p + Vec2::new(7.0, 7.0),
                    p + Vec2::new(-7.0, 7.0),
                    p + Vec2::new(-7.0, -7.0),
                ],
                Pen::solid(palette::BLACK, 1.5),
                false,
            );
        }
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
