//! Reading and writing Wavefront OBJ (see the module's introduction in [`super`]).

use std::fmt::Write as _;

use glam::Vec3;

use super::Mesh;

impl Mesh {
    /// The mesh as OBJ text (positions written exactly: reading it back gives the same
    /// numbers).
    pub fn to_obj(&self, comment: &str) -> String {
        let mut s = String::new();
        for line in comment.lines() {
            let _ = writeln!(s, "# {line}");
        }
        for p in &self.positions {
            let _ = writeln!(s, "v {:?} {:?} {:?}", p.x, p.y, p.z);
        }
        for t in &self.triangles {
            let _ = writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1);
        }
        s
    }

    /// Reads an OBJ file; the error names the file and the line.
    pub fn read_obj(path: &std::path::Path) -> Result<Mesh, String> {
        let text =
            std::fs::read_to_string(path).map_err(|e| format!("--mesh {}: {e}", path.display()))?;
        Mesh::parse_obj(&text).map_err(|e| format!("{}:{e}", path.display()))
    }

    /// Parses OBJ text (see the module's introduction); the error starts with the line
    /// number.
    pub fn parse_obj(text: &str) -> Result<Mesh, String> {
        let mut mesh = Mesh::built(Vec::new(), Vec::new());
        let mut faces: Vec<(usize, Vec<i64>, i64)> = Vec::new();
        for (n, line) in text.lines().enumerate() {
            let n = n + 1;
            let mut words = line.split_whitespace();
            match words.next() {
                Some("v") => {
                    let xyz: Vec<f32> = words
                        .take(3)
                        .map(|w| w.parse::<f32>())
                        .collect::<Result<_, _>>()
                        .map_err(|_| format!("{n}: a vertex needs three numbers"))?;
                    if xyz.len() != 3 || !xyz.iter().all(|x| x.is_finite()) {
                        return Err(format!("{n}: a vertex needs three finite numbers"));
                    }
                    mesh.positions.push(Vec3::new(xyz[0], xyz[1], xyz[2]));
                }
                Some("f") => {
                    let corners: Vec<i64> = words
                        .map(|w| w.split('/').next().unwrap_or("").parse::<i64>())
                        .collect::<Result<_, _>>()
                        .map_err(|_| format!("{n}: a face's corners are vertex numbers"))?;
                    if corners.len() < 3 {
                        return Err(format!("{n}: a face needs at least three corners"));
                    }
                    faces.push((n, corners, mesh.positions.len() as i64));
                }
                _ => {}
            }
        }
        let count = mesh.positions.len() as i64;
        for (n, corners, so_far) in faces {
            // A negative index counts back from the last vertex before the face.
            let index = |i: i64| -> Result<u32, String> {
                let k = if i < 0 { so_far + i } else { i - 1 };
                if i == 0 || !(0..count).contains(&k) {
                    return Err(format!(
                        "{n}: vertex {i} does not exist (the file has {count} vertices)"
                    ));
                }
                Ok(k as u32)
            };
            let first = index(corners[0])?;
            for pair in corners[1..].windows(2) {
                let t = [first, index(pair[0])?, index(pair[1])?];
                // A triangle the tracer cannot use is refused here, where its line is known.
                let [a, b, c] = t.map(|k| mesh.positions[k as usize]);
                if let Err(e) = crate::intersection::Triangle::new(a, b, c) {
                    return Err(format!("{n}: {e} (vertices {})", corners_named(&t)));
                }
                mesh.triangles.push(t);
                mesh.lines.push(n);
            }
        }
        if mesh.triangles.is_empty() {
            return Err("1: the file has no faces".to_string());
        }
        Ok(mesh)
    }
}

/// A triangle's corners as the file numbers them (from 1).
fn corners_named(t: &[u32; 3]) -> String {
    format!("{}, {}, {}", t[0] + 1, t[1] + 1, t[2] + 1)
}
