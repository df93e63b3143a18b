//! Writes `assets/meshes/torus.obj`, the small OBJ file the workbook ships: the torus
//! chapter 8 builds in code, so that reading the file back can be checked against it
//! (`tests/ch08_acceleration.rs`).
//!
//!     cargo run --example write_torus_obj

use whitted::mesh::Mesh;

fn main() {
    let mesh = Mesh::torus(1.0, 0.4, 24, 12);
    let text = mesh.to_obj(
        "A torus (major radius 1, minor 0.4, 24 × 12 quads), written by\n\
         `cargo run --example write_torus_obj` from whitted::mesh::Mesh::torus.",
    );
    std::fs::write("assets/meshes/torus.obj", text).expect("write assets/meshes/torus.obj");
}
