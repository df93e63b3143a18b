//! Chapter 12's measurements: the paper's model against the workbook's on the chapter's
//! scene at 640×480, one ray per pixel, one thread (median of five renders): what each
//! costs per ray, where their pictures differ and by how much, and what the fixed `t_min`
//! changes. Writes the difference, four times magnified, to
//! `out/ch12_whitted1980-difference.png`.
//!
//!     cargo run --release -p whitted-tools --example whitted_models

use whitted::adaptive::Adaptive;
use whitted::bvh::BvhKind;
use whitted::camera::Camera;
use whitted::metrics::image_error;
use whitted::output::{PngColor, write_png_atomic};
use whitted::ray::TRange;
use whitted::scenes::whitted1980::whitted1980;
use whitted::tracer::TraceSettings;
use whitted::whitted1980::{self, Model};
use whitted_tools::measure::{Sample, measure, measure_with};

const SIZE: (u32, u32) = (640, 480);

/// The settings the chapter runs `model` with: the paper's fixed `t_min` unless `bound`.
fn settings(model: Model, bound: bool) -> (Model, TraceSettings) {
    let s = TraceSettings {
        offset: if bound {
            Model::Workbook.offset()
        } else {
            Model::Paper.offset()
        },
        ..whitted1980::settings()
    };
    (model, s)
}

/// The chapter's `trace()` under `model`.
fn trace(model: Model) -> whitted::render::Trace<'static> {
    match model {
        Model::Paper => &whitted1980::trace_paper,
        Model::Workbook => &|t, r| t.trace_primary(r),
    }
}

fn render((model, s): (Model, TraceSettings)) -> Sample {
    let scene = match s.bvh {
        Some(kind) => whitted1980().with_bvh(kind),
        None => whitted1980(),
    };
    measure(trace(model), &scene, &s, (SIZE.0, SIZE.1, 1), 5)
}

/// The largest channel difference of each pixel, in 8-bit levels.
fn pixel_differences(a: &Sample, b: &Sample) -> Vec<u8> {
    (a.image.bytes.chunks(3))
        .zip(b.image.bytes.chunks(3))
        .map(|(p, q)| (0..3).map(|i| p[i].abs_diff(q[i])).max().unwrap_or(0))
        .collect()
}

fn main() {
    let paper = render(settings(Model::Paper, false));
    let paper_bound = render(settings(Model::Paper, true));
    let workbook = render(settings(Model::Workbook, true));
    let pixels = f64::from(SIZE.0 * SIZE.1);

    println!("| model | offsets | rays per pixel | ms (1 thread) | ns per ray | acne pixels |");
    println!("|---|---|---:|---:|---:|---:|");
    for (name, offsets, s) in [
        ("paper", "fixed t_min", &paper),
        ("paper", "error bound", &paper_bound),
        ("workbook", "error bound", &workbook),
    ] {
        let ns = s.seconds * 1e9 / (s.rays_per_pixel * pixels);
        println!(
            "| {name} | {offsets} | {:.2} | {:.1} | {ns:.0} | {} |",
            s.rays_per_pixel,
            s.seconds * 1e3,
            s.acne
        );
    }

    // Where the two models differ, by what the eye's ray meets first.
    let scene = whitted1980();
    let camera = Camera::new(&scene.camera, SIZE.0, SIZE.1).expect("the chapter's camera");
    let diff = pixel_differences(&paper, &workbook);
    let names = ["floor", "glass sphere", "mirror sphere", "sky"];
    let mut by_part = [(0u32, 0u32, 0u32); 4];
    for (i, &d) in diff.iter().enumerate() {
        let (x, y) = (i as u32 % SIZE.0, i as u32 / SIZE.0);
        let ray = camera.primary_ray(x, y, 0);
        let part = match scene.closest_hit(&ray, TRange::FORWARD) {
            Some(h) => names
                .iter()
                .position(|n| *n == scene.objects()[h.object].name)
                .unwrap_or(3),
            None => 3,
        };
        let tally = &mut by_part[part];
        tally.0 += 1;
        tally.1 += u32::from(d > 2);
        tally.2 += u32::from(d > 16);
    }
    let e = image_error(&paper.image, &workbook.image).expect("same size");
    println!();
    println!(
        "paper against workbook: RMSE {:.2} levels, largest {} levels",
        e.rmse, e.max
    );
    println!("| the eye sees | pixels | differ by > 2 levels | by > 16 levels |");
    println!("|---|---:|---:|---:|");
    for (name, (n, over2, over16)) in names.iter().zip(by_part) {
        let share = |k: u32| 100.0 * f64::from(k) / f64::from(n.max(1));
        println!(
            "| {name} | {n} | {:.1} % | {:.1} % |",
            share(over2),
            share(over16)
        );
    }

    // What the fixed t_min changes in the paper's own picture.
    let offsets = pixel_differences(&paper, &paper_bound);
    let changed = offsets.iter().filter(|&&d| d > 0).count();
    let e = image_error(&paper.image, &paper_bound.image).expect("same size");
    println!();
    println!(
        "paper, fixed t_min against error bound: {changed} pixels differ, RMSE {:.3}, largest {} levels",
        e.rmse, e.max
    );

    // Whitted's bounding volumes, the workbook's way: `--bvh sah`. Over three objects no tree
    // is built (up to 16 bounded objects are tested one by one, which is faster there), so
    // this measures only the cost of asking: the node count says so.
    let tree = render((
        Model::Paper,
        TraceSettings {
            bvh: Some(BvhKind::Sah),
            ..settings(Model::Paper, false).1
        },
    ));
    let nodes = whitted1980()
        .with_bvh(BvhKind::Sah)
        .tree()
        .map_or(0, |b| b.node_count());
    println!();
    println!(
        "paper, --bvh sah over the 3 objects: {nodes} tree nodes (none is built for so few), \
         {:.1} ms against {:.1} ms without (identical image: {})",
        tree.seconds * 1e3,
        paper.seconds * 1e3,
        tree.image.bytes == paper.image.bytes
    );

    // Whitted's adaptive supersampling against evenly spread rays, at 320×240 against a
    // 64-ray reference (the paper's model).
    let scene = whitted1980();
    let (model, s) = settings(Model::Paper, false);
    let small =
        |spp, adaptive| measure_with(trace(model), &scene, &s, (320, 240, spp), 1, adaptive);
    let reference = small(64, None);
    println!();
    println!("| 320×240 | rays per pixel | RMSE against 64 rays per pixel |");
    println!("|---|---:|---:|");
    let adaptive = |threshold| Adaptive {
        threshold,
        max_level: 3,
    };
    for (name, spp, a) in [
        ("1 ray per pixel", 1, None),
        ("4 rays per pixel", 4, None),
        ("16 rays per pixel", 16, None),
        ("--adaptive 0.1 (--max-level 3)", 1, Some(adaptive(0.1))),
        ("--adaptive 0.03 (--max-level 3)", 1, Some(adaptive(0.03))),
    ] {
        let run = small(spp, a);
        let e = image_error(&run.image, &reference.image).expect("same size");
        println!("| {name} | {:.2} | {:.2} |", run.rays_per_pixel, e.rmse);
    }

    // The difference, magnified four times.
    let bytes: Vec<u8> = (paper.image.bytes.iter())
        .zip(&workbook.image.bytes)
        .map(|(&a, &b)| a.abs_diff(b).saturating_mul(4))
        .collect();
    let path = std::path::Path::new("out/ch12_whitted1980-difference.png");
    let _ = std::fs::create_dir_all("out");
    write_png_atomic(path, SIZE.0, SIZE.1, PngColor::Rgb8, &bytes).expect("write the difference");
    println!("difference ×4: {}", path.display());
}
