//! Chapter 11: how many of the chapter's rays per pixel give the card's own noise. The
//! faithful card at 64 rays per pixel against a faithful 1024-ray reference, and the
//! chapter's card (Sobol's points, and Halton's) at fewer rays against its own 1024-ray
//! reference, each reference made with other numbers (seed 1): RMSE in 8-bit levels, and
//! the render's time on one thread (median of three at 128×128, one run at larger sizes;
//! the references use every core).
//!
//!     cargo run --release -p whitted-tools --example card_equal_noise          # 128×128, about a minute
//!     cargo run --release -p whitted-tools --example card_equal_noise -- 512   # the card's size, minutes

use whitted::bvh::BvhKind;
use whitted::card;
use whitted::metrics::image_error;
use whitted::render::{PixelRule, RenderOptions};

type OwnPixels = &'static dyn PixelRule;
use whitted::sampling::Sampler;
use whitted::scenes::card::card;
use whitted_tools::measure::{Sample, measure_render};

fn render(
    side: u32,
    own: Option<OwnPixels>,
    (sampler, seed): (Sampler, u64),
    spp: u32,
    threads: usize,
    runs: usize,
) -> Sample {
    let scene = card().with_bvh(BvhKind::Sah);
    let options = RenderOptions {
        spp,
        threads,
        pixels: own,
        ..RenderOptions::default()
    };
    let mut settings = card::settings();
    settings.sampling.sampler = sampler;
    settings.sampling.seed = seed;
    measure_render(
        &card::trace,
        &scene,
        &settings,
        (side, side),
        runs,
        &options,
    )
}

fn main() {
    let side: u32 = match std::env::args().nth(1) {
        None => 128,
        Some(a) => match a.parse() {
            Ok(n) if (1..=4096).contains(&n) => n,
            _ => {
                eprintln!(
                    "card_equal_noise: the side must be a number of pixels, 1..=4096 (got {a:?})"
                );
                std::process::exit(2);
            }
        },
    };
    let runs = if side <= 128 { 3 } else { 1 };
    let faithful: Option<OwnPixels> = Some(&card::Faithful);
    // The references draw other numbers (seed 1) than the renders (seed 0): a reference
    // that shared a render's first samples would agree with it more than chance allows.
    let reference = render(side, None, (Sampler::Sobol, 1), 1024, 0, 1).image;
    let faithful_reference = render(side, faithful, (Sampler::Sobol, 1), 1024, 0, 1).image;
    println!("{side}×{side}, one thread, {runs} run(s) each\n");
    println!("| made | rays per pixel (primary) | ms (1 thread) | RMSE | max |");
    println!("|---|---:|---:|---:|---:|");
    let f = render(side, faithful, (Sampler::Sobol, 0), 64, 1, runs);
    let e = image_error(&f.image, &faithful_reference).expect("same size");
    println!(
        "| --faithful | 64 | {:.0} | {:.2} | {} |",
        f.seconds * 1e3,
        e.rmse,
        e.max
    );
    for sampler in [Sampler::Sobol, Sampler::Halton] {
        for spp in [16, 20, 22, 24, 26, 28, 32, 36, 48, 64] {
            let row = render(side, None, (sampler, 0), spp, 1, runs);
            let e = image_error(&row.image, &reference).expect("same size");
            println!(
                "| the chapter's ({}) | {spp} | {:.0} | {:.2} | {} |",
                sampler.name(),
                row.seconds * 1e3,
                e.rmse,
                e.max
            );
        }
    }
}
