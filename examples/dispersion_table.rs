//! `cargo run --example dispersion_table`: the named media of chapter 9, with their indices
//! at Fraunhofer's lines, their Abbe numbers, and the minimum deviation of a 60° prism of
//! each in air, as the Markdown table docs/ch09_dispersion.md shows.

use whitted::dispersion::{LINE_C, LINE_D, LINE_F, MEDIA};
use whitted::scenes::dispersion::minimum_deviation;

fn main() {
    println!(
        "| `--material` | what | η_F (486.1 nm) | η_d (587.6 nm) | η_C (656.3 nm) | η_F − η_C | V_d | 60° prism: δ_min at d |"
    );
    println!("|---|---|---:|---:|---:|---:|---:|---:|");
    for m in MEDIA {
        let (f, d, c) = (m.index(LINE_F), m.index(LINE_D), m.index(LINE_C));
        // The catalogue's index is already relative to the air around the prism.
        let delta = minimum_deviation(60f32.to_radians(), d);
        let delta = if delta.is_finite() {
            format!("{:.2}°", delta.to_degrees())
        } else {
            "none (total internal reflection)".to_string()
        };
        println!(
            "| {} | {} | {f:.5} | {d:.5} | {c:.5} | {:.5} | {:.2} | {delta} |",
            m.name,
            m.title,
            f - c,
            m.abbe()
        );
    }
}
