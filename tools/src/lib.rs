//! The workbook's measuring tools, kept out of the student's crate: `cargo build` and
//! `cargo test` at the top of the repository compile none of this. The speed-against-error
//! report (`cargo run --release -p whitted-tools --bin report`), the measuring examples
//! (`cargo run --release -p whitted-tools --example card_noise`, …) and the ceiling bench
//! (`cargo bench -p whitted-tools --bench ceiling`) share [`measure`].

pub mod measure;
