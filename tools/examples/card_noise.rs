//! Chapter 11's measurements: what each of the card chapter's choices buys. At 128×128
//! (a sixteenth of the card's pixels), each way of making the card against a 1024-ray
//! reference made the same way: RMSE in 8-bit levels, rays per pixel, and the render's
//! time on one thread (median of three); then what the random numbers cost.
//!
//!     cargo run --release -p whitted-tools --example card_noise

use std::time::Instant;

use whitted::bvh::BvhKind;
use whitted::card;
use whitted::metrics::image_error;
use whitted::random::CRand;
use whitted::render::{PixelRule, RenderOptions};

type OwnPixels = &'static dyn PixelRule;
use whitted::sampling::{SampleIndex, Sampler, Sampling};
use whitted::scenes::card::card;
use whitted::tracer::TraceSettings;
use whitted_tools::measure::{Sample, measure_render};

const SIDE: u32 = 128;

/// The chapter's settings (`card::settings`) with another sampler or tree.
fn settings(sampler: Sampler, bvh: Option<BvhKind>) -> TraceSettings {
    let mut s = card::settings();
    s.sampling.sampler = sampler;
    s.bvh = bvh;
    s
}

/// The card at `spp` rays per pixel on `threads` threads (0: one per core), `runs` times,
/// its pixels made the card's way when `own` says: the image, rays per pixel, median time.
fn render(
    s: TraceSettings,
    own: Option<OwnPixels>,
    spp: u32,
    threads: usize,
    runs: usize,
) -> Sample {
    let scene = match s.bvh {
        Some(kind) => card().with_bvh(kind),
        None => card(),
    };
    let options = RenderOptions {
        spp,
        threads,
        pixels: own,
        ..RenderOptions::default()
    };
    measure_render(&card::trace, &scene, &s, (SIDE, SIDE), runs, &options)
}

fn main() {
    let chapter = settings(Sampler::Sobol, Some(BvhKind::Sah));
    let faithful: Option<OwnPixels> = Some(&card::Faithful);
    // The references draw other numbers (seed 1) than the rows (seed 0): a reference that
    // shared a row's first samples would agree with it more than chance allows.
    let seeded = TraceSettings {
        sampling: Sampling {
            seed: 1,
            ..chapter.sampling
        },
        ..chapter
    };
    let reference = render(seeded, None, 1024, 0, 1).image;
    let faithful_reference = render(seeded, faithful, 1024, 0, 1).image;
    println!("| made | rays per pixel | ms (1 thread) | RMSE | max |");
    println!("|---|---:|---:|---:|---:|");
    let rows: [(&str, TraceSettings, Option<OwnPixels>, &_); 6] = [
        (
            "the chapter's: Sobol, a SAH tree",
            chapter,
            None,
            &reference,
        ),
        (
            "Halton in place of Sobol's",
            settings(Sampler::Halton, Some(BvhKind::Sah)),
            None,
            &reference,
        ),
        (
            "random points in place of Sobol's",
            settings(Sampler::Random, Some(BvhKind::Sah)),
            None,
            &reference,
        ),
        (
            "R2 in place of Sobol's",
            settings(Sampler::R2, Some(BvhKind::Sah)),
            None,
            &reference,
        ),
        (
            "no tree: every sphere tested",
            settings(Sampler::Sobol, None),
            None,
            &reference,
        ),
        (
            "--faithful (against a faithful reference)",
            chapter,
            faithful,
            &faithful_reference,
        ),
    ];
    for (name, s, own, against) in rows {
        let row = render(s, own, 64, 1, 3);
        let e = image_error(&row.image, against).expect("same size");
        println!(
            "| {name} | {:.1} | {:.0} | {:.2} | {} |",
            row.rays_per_pixel,
            row.seconds * 1e3,
            e.rmse,
            e.max
        );
    }
    // The random numbers alone: as many as `--faithful` draws at 512×512, four per sample
    // and two per hit (95 160 706, counted once with a counter in `CRand::next_f32`: 14.0
    // million hits), from C's rand() and, half as many points of two numbers, from Sobol's
    // and Halton's points.
    let draws: u64 = 95_160_706;
    let start = Instant::now();
    let mut g = CRand::new(1);
    let mut sum = 0.0f64;
    for _ in 0..draws {
        sum += f64::from(g.next_f32());
    }
    let crand = start.elapsed().as_secs_f64();
    let points = |sampler: Sampler| {
        let start = Instant::now();
        let mut sum = 0.0f64;
        for i in 0..draws / 2 {
            let s = SampleIndex {
                pixel: ((i / 64 % 512) as u32, (i / 32768) as u32),
                k: (i % 64) as u32,
                n: 64,
                seed: 0,
            };
            sum += sampler.point(s, 1 + (i % 3) as u32).x;
        }
        (start.elapsed().as_secs_f64(), sum)
    };
    let (sobol, sum_s) = points(Sampler::Sobol);
    let (halton, sum_h) = points(Sampler::Halton);
    println!(
        "\n{draws} numbers: C's rand() {crand:.2} s; as points of two: Sobol's {sobol:.2} s, \
         Halton's {halton:.2} s (sums {sum:.0}, {sum_s:.0}, {sum_h:.0})"
    );
}
