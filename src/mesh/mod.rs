//! Triangle meshes (chapter 8): built in code — an icosphere, a torus, a heightfield — or
//! read from a Wavefront OBJ file.
//!
//! A mesh is a list of corner positions and a list of triangles, each three indices into
//! it, anticlockwise seen from outside. Triangles that share an edge share its two corners
//! (the same numbers, not copies that happen to be equal), which is what lets the
//! watertight test ([`crate::intersection::triangle`]) close every seam.
//!
//! The OBJ reader takes what a mesh needs and no more: `v x y z` lines and `f` lines of
//! one-based (or negative, counted from the end) vertex indices, in any of the forms
//! `i`, `i/t`, `i//n`, `i/t/n`; a face of more than three corners is split into a fan.
//! Every other line (`vn`, `vt`, `o`, `g`, `usemtl`, `s`, comments) is skipped. Errors
//! name the file and the line. A small reader costs nothing to build; the `tobj` crate
//! would add a dependency (0.26 s of clean build without its default features, 3.3 s with
//! them) for features, materials and texture coordinates, no chapter uses
//! (`docs/ch08_acceleration.md` has the measurement).

use glam::Vec3;

mod obj;

/// Corner positions and triangles (indices into `positions`), and optionally a normal at
/// each corner (empty: flat triangles). The fields are private, so that every corner index
/// names a position: [`Mesh::new`] checks it (and that the positions are finite), the
/// generators below build it so, and nothing can change it after. Whether each triangle
/// is one the tracer can use (finite, with an area, after any [`Mesh::transformed`]) is
/// checked where the mesh becomes triangles, by [`crate::scene::Scene::with_mesh`].
#[derive(Clone, Debug)]
pub struct Mesh {
    positions: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
    /// One per position, or none. Smooth triangles shade with them
    /// ([`crate::intersection::Triangle::smooth`]).
    normals: Vec<Vec3>,
    /// For a mesh read from OBJ text, the line of the `f` each triangle came from (for the
    /// reason a triangle is refused); empty for a mesh built in code.
    lines: Vec<usize>,
}

/// Two meshes are equal when their positions, triangles and normals are (where a triangle
/// was read from is not part of the mesh).
impl PartialEq for Mesh {
    fn eq(&self, other: &Mesh) -> bool {
        (&self.positions, &self.triangles, &self.normals)
            == (&other.positions, &other.triangles, &other.normals)
    }
}

impl Mesh {
    /// The mesh with these corner positions and triangles (three indices into `positions`
    /// each, anticlockwise seen from outside), or the reason it cannot be one: a position
    /// that is not finite, or a corner index past the last position. Whether each triangle
    /// has an area is for [`crate::scene::Scene::with_mesh`] to say, since scaling a mesh
    /// can change it.
    pub fn new(positions: Vec<Vec3>, triangles: Vec<[u32; 3]>) -> Result<Mesh, String> {
        if let Some(i) = positions.iter().position(|p| !p.is_finite()) {
            return Err(format!("position {i} ({}) is not finite", positions[i]));
        }
        let count = positions.len();
        for (i, t) in triangles.iter().enumerate() {
            if let Some(&k) = t.iter().find(|&&k| k as usize >= count) {
                return Err(format!(
                    "triangle {i} names corner {k}, but the mesh has {count} positions (0 to {})",
                    count.saturating_sub(1)
                ));
            }
        }
        Ok(Mesh {
            positions,
            triangles,
            normals: Vec::new(),
            lines: Vec::new(),
        })
    }

    /// The corner positions.
    pub fn positions(&self) -> &[Vec3] {
        &self.positions
    }

    /// The triangles, three indices into [`Mesh::positions`] each.
    pub fn triangles(&self) -> &[[u32; 3]] {
        &self.triangles
    }

    /// The normals at the corners, one per position, or none (flat triangles).
    pub fn normals(&self) -> &[Vec3] {
        &self.normals
    }

    /// For a mesh read from a file, the line of the face triangle `i` came from.
    pub fn line_of(&self, i: usize) -> Option<usize> {
        self.lines.get(i).copied()
    }

    /// The three corners of triangle `i`.
    pub fn corners(&self, i: usize) -> [Vec3; 3] {
        self.triangles[i].map(|k| self.positions[k as usize])
    }

    /// The same mesh with a normal at each corner: the sum of the normals of the triangles
    /// around it, each weighted by its area (the cross product's length), made unit length.
    /// Shaded with them, a mesh of flat triangles looks like the smooth surface it stands for.
    /// The sums are taken in `f32`, or in `f64` where an `f32` sum would over- or underflow
    /// (a mesh far larger or smaller than a unit): every corner of a triangle with an area
    /// then gets a unit normal, at any scale `f32` holds.
    pub fn with_smooth_normals(mut self) -> Mesh {
        let mut sums = vec![Vec3::ZERO; self.positions.len()];
        let mut used = vec![false; self.positions.len()];
        for t in &self.triangles {
            let [a, b, c] = t.map(|k| self.positions[k as usize]);
            let area_normal = (b - a).cross(c - a);
            for &k in t {
                sums[k as usize] += area_normal;
                used[k as usize] = true;
            }
        }
        let normal_f32 =
            |n: &Vec3| (f32::MIN_POSITIVE..f32::INFINITY).contains(&n.length_squared());
        if sums.iter().zip(&used).all(|(n, &u)| !u || normal_f32(n)) {
            self.normals = sums.into_iter().map(|n| n.normalize_or_zero()).collect();
            return self;
        }
        let mut wide = vec![glam::DVec3::ZERO; self.positions.len()];
        for t in &self.triangles {
            let [a, b, c] = t.map(|k| self.positions[k as usize].as_dvec3());
            let area_normal = (b - a).cross(c - a);
            for &k in t {
                wide[k as usize] += area_normal;
            }
        }
        self.normals = wide
            .into_iter()
            .map(|n| n.normalize_or_zero().as_vec3())
            .collect();
        self
    }

    /// The corner normals of triangle `i`, when the mesh has them.
    pub fn corner_normals(&self, i: usize) -> Option<[Vec3; 3]> {
        (self.normals.len() == self.positions.len())
            .then(|| self.triangles[i].map(|k| self.normals[k as usize]))
    }

    /// A mesh the generators below build, whose indices are right by construction (checked
    /// in debug builds).
    fn built(positions: Vec<Vec3>, triangles: Vec<[u32; 3]>) -> Mesh {
        debug_assert!(
            triangles
                .iter()
                .flatten()
                .all(|&k| (k as usize) < positions.len())
        );
        Mesh {
            positions,
            triangles,
            normals: Vec::new(),
            lines: Vec::new(),
        }
    }

    /// The mesh scaled about the origin by `scale`, then moved by `offset`.
    pub fn transformed(mut self, scale: f32, offset: Vec3) -> Mesh {
        for p in &mut self.positions {
            *p = *p * scale + offset;
        }
        self
    }

    /// A unit sphere made by splitting each face of an icosahedron into four,
    /// `subdivisions` times, and pushing the new corners out onto the sphere: 20·4ⁿ
    /// triangles.
    pub fn icosphere(subdivisions: u32) -> Mesh {
        let g = (1.0 + 5f32.sqrt()) / 2.0;
        let positions = [
            (-1.0, g, 0.0),
            (1.0, g, 0.0),
            (-1.0, -g, 0.0),
            (1.0, -g, 0.0),
            (0.0, -1.0, g),
            (0.0, 1.0, g),
            (0.0, -1.0, -g),
            (0.0, 1.0, -g),
            (g, 0.0, -1.0),
            (g, 0.0, 1.0),
            (-g, 0.0, -1.0),
            (-g, 0.0, 1.0),
        ];
        let mut mesh = Mesh::built(
            positions
                .iter()
                .map(|&(x, y, z)| Vec3::new(x, y, z).normalize())
                .collect(),
            vec![
                [0, 11, 5],
                [0, 5, 1],
                [0, 1, 7],
                [0, 7, 10],
                [0, 10, 11],
                [1, 5, 9],
                [5, 11, 4],
                [11, 10, 2],
                [10, 7, 6],
                [7, 1, 8],
                [3, 9, 4],
                [3, 4, 2],
                [3, 2, 6],
                [3, 6, 8],
                [3, 8, 9],
                [4, 9, 5],
                [2, 4, 11],
                [6, 2, 10],
                [8, 6, 7],
                [9, 8, 1],
            ],
        );
        for _ in 0..subdivisions {
            mesh = mesh.subdivided();
        }
        mesh
    }

    /// Each triangle split into four at its edges' midpoints, pushed onto the unit sphere;
    /// a midpoint is made once and shared by the two triangles of its edge.
    fn subdivided(&self) -> Mesh {
        let mut positions = self.positions.clone();
        let mut midpoints = std::collections::HashMap::new();
        let mut mid = |a: u32, b: u32| -> u32 {
            *midpoints.entry((a.min(b), a.max(b))).or_insert_with(|| {
                let p = (positions[a as usize] + positions[b as usize]).normalize();
                positions.push(p);
                (positions.len() - 1) as u32
            })
        };
        let mut triangles = Vec::with_capacity(self.triangles.len() * 4);
        for &[a, b, c] in &self.triangles {
            let (ab, bc, ca) = (mid(a, b), mid(b, c), mid(c, a));
            triangles.extend([[a, ab, ca], [b, bc, ab], [c, ca, bc], [ab, bc, ca]]);
        }
        Mesh::built(positions, triangles)
    }

    /// A torus about the y axis: the tube of radius `minor` around the circle of radius
    /// `major`, with `around` × `tube` quads, two triangles each.
    pub fn torus(major: f32, minor: f32, around: u32, tube: u32) -> Mesh {
        let tau = std::f32::consts::TAU;
        let mut positions = Vec::new();
        for i in 0..around {
            let (su, cu) = (tau * i as f32 / around as f32).sin_cos();
            for j in 0..tube {
                let (sv, cv) = (tau * j as f32 / tube as f32).sin_cos();
                let r = major + minor * cv;
                positions.push(Vec3::new(r * cu, minor * sv, r * su));
            }
        }
        let at = |i: u32, j: u32| (i % around) * tube + (j % tube);
        Mesh::built(positions, quads(around, tube, at, false))
    }

    /// A prism: the triangle with corners `section` (x, z) extruded along y from `bottom` to
    /// `top`. Two end caps and three sides of two triangles each, wound so that every face's
    /// normal points out of the solid (chapter 9's prism).
    pub fn prism(section: [(f32, f32); 3], bottom: f32, top: f32) -> Mesh {
        let positions: Vec<Vec3> = [bottom, top]
            .iter()
            .flat_map(|&y| section.map(|(x, z)| Vec3::new(x, y, z)))
            .collect();
        let mut triangles = vec![[0, 1, 2], [3, 4, 5]];
        for i in 0..3 {
            let j = (i + 1) % 3;
            triangles.extend([[i, j, j + 3], [i, j + 3, i + 3]]);
        }
        // Wind each face to face away from the middle of the (convex) solid.
        let middle = positions.iter().sum::<Vec3>() / positions.len() as f32;
        for t in &mut triangles {
            let [a, b, c] = t.map(|k| positions[k as usize]);
            if (b - a).cross(c - a).dot((a + b + c) / 3.0 - middle) < 0.0 {
                t.swap(1, 2);
            }
        }
        Mesh::built(positions, triangles)
    }

    /// The quadrilateral with these corners, in order round it: two triangles, `0 1 2` and
    /// `0 2 3`, anticlockwise seen from the side it faces.
    pub fn quad(corners: [Vec3; 4]) -> Mesh {
        Mesh::built(corners.to_vec(), vec![[0, 1, 2], [0, 2, 3]])
    }

    /// A heightfield over the square `[−1, 1]²` in x and z, `n × n` cells, with height
    /// `height(x, z)`; its top faces up.
    pub fn heightfield(n: u32, height: impl Fn(f32, f32) -> f32) -> Mesh {
        let mut positions = Vec::new();
        for i in 0..=n {
            for j in 0..=n {
                let (x, z) = (
                    2.0 * i as f32 / n as f32 - 1.0,
                    2.0 * j as f32 / n as f32 - 1.0,
                );
                positions.push(Vec3::new(x, height(x, z), z));
            }
        }
        let at = |i: u32, j: u32| i * (n + 1) + j;
        Mesh::built(positions, quads(n, n, at, true))
    }
}

/// Two triangles for each of the `rows × cols` quads of a grid whose corner `(i, j)` is
/// vertex `at(i, j)`; `flip` turns them over (the other side outward).
fn quads(rows: u32, cols: u32, at: impl Fn(u32, u32) -> u32, flip: bool) -> Vec<[u32; 3]> {
    let mut triangles = Vec::with_capacity(2 * (rows * cols) as usize);
    for i in 0..rows {
        for j in 0..cols {
            let (a, b, c, d) = (at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
            if flip {
                triangles.extend([[a, d, c], [a, c, b]]);
            } else {
                triangles.extend([[a, c, b], [a, d, c]]);
            }
        }
    }
    triangles
}
