//! The functions a student writes in the lab, chapter by chapter: where each is, what it
//! must do, the page section that teaches it, and a hint. `cargo lab start` replaces each
//! one's body with a `todo!` that says all of this; `docs/lab.md` has the same table.
//!
//! A function belongs to the first chapter whose tests need it: `reflect` is chapter 3's,
//! since chapter 3's highlight mirrors the light with it, before chapter 5 mirrors rays.

/// One function of the course, as the lab blanks it.
#[derive(Clone, Copy, Debug)]
pub struct Blank {
    pub chapter: u32,
    /// The chapter's test file, `tests/<test>.rs`, and its page, `docs/<test>.md`.
    pub test: &'static str,
    /// The file, from the workbook's root, and the function's name in it (one `fn` of that
    /// name in the file).
    pub file: &'static str,
    pub name: &'static str,
    /// What the function must do, in one line.
    pub what: &'static str,
    /// The page section to read.
    pub section: &'static str,
    /// A hint: the formula, or where the usual mistake lies.
    pub hint: &'static str,
}

impl Blank {
    /// The page that teaches it.
    pub fn page(&self) -> String {
        format!("docs/{}.md", self.test)
    }
}

/// Every blank, in the order a student writes them.
pub const BLANKS: &[Blank] = &[
    Blank {
        chapter: 1,
        test: "ch01_rays",
        file: "src/camera.rs",
        name: "basis",
        what: "the camera's unit vectors w (forward), u (right) and v (true up) from the view direction and the up hint",
        section: "The camera, as the course gives it",
        hint: "w = the direction made unit length; u = w × up, normalised; v = u × w. Refuse a direction with no length (unit() gives None) and an up that runs along w (|w × up| tiny).",
    },
    Blank {
        chapter: 1,
        test: "ch01_rays",
        file: "src/camera.rs",
        name: "half_extent",
        what: "half the width and half the height of the image plane at distance 1, for a vertical field of view in degrees",
        section: "The image plane and the pixel centres",
        hint: "half height = tan(φ/2) with φ in radians; half width = half height · width/height, so that pixels are square.",
    },
    Blank {
        chapter: 1,
        test: "ch01_rays",
        file: "src/camera.rs",
        name: "ray_at",
        what: "the primary ray from the eye through the point (x, y) of the image, y counted from the top",
        section: "The image plane and the pixel centres",
        hint: "s = (2x/width − 1)·half_width, t = (1 − 2y/height)·half_height, d = normalize(w + s·u + t·v); Ray::from_unit(position, d).",
    },
    Blank {
        chapter: 2,
        test: "ch02_intersection",
        file: "src/intersection/sphere.rs",
        name: "roots_stable",
        what: "both roots t0 ≤ t1 of the ray–sphere quadratic, in the form that keeps its digits; None when the line misses",
        section: "The stable form",
        hint: "With f = o − c and b = f·d (d is unit): the discriminant is r² − |f − b·d|²; q = −b − sign(b)·√disc, and the roots are q and c/q with c = |f|² − r², in order.",
    },
    Blank {
        chapter: 2,
        test: "ch02_intersection",
        file: "src/intersection/plane.rs",
        name: "hit_t",
        what: "the t at which the ray meets the plane, when it lies strictly inside the range; None for a ray parallel to it",
        section: "Ray and plane",
        hint: "t = (p0 − o)·n / (d·n); a denominator of 0 is a parallel ray. range.surrounds(t) says whether it counts.",
    },
    Blank {
        chapter: 2,
        test: "ch02_intersection",
        file: "src/scene.rs",
        name: "closest_in_list",
        what: "the nearest hit among all objects with t in the range, and its surface point (hit_on)",
        section: "The closest hit, and which face",
        hint: "Ask each object's shape for hit_t; after a hit at t only nearer hits can win, so shrink the range to it (range.until(t)). Only the winner pays for hit_on.",
    },
    Blank {
        chapter: 3,
        test: "ch03_shading",
        file: "src/shading.rs",
        name: "reflect",
        what: "the mirror image of l about the unit normal n, r = 2(n·l)n − l",
        section: "The model",
        hint: "l points away from the surface; |r| = |l|.",
    },
    Blank {
        chapter: 3,
        test: "ch03_shading",
        file: "src/shading.rs",
        name: "phong",
        what: "one light's Lambert term k_d·C·I·(n·l) and highlight k_s·I·(r·v)^shininess, and r·v",
        section: "The model",
        hint: "The highlight only where k_s > 0 and r·v > 0 (a negative cosine to an even power is a highlight on the wrong side); it has the light's colour, not the surface's.",
    },
    Blank {
        chapter: 3,
        test: "ch03_shading",
        file: "src/shading.rs",
        name: "direct_illumination",
        what: "ambient plus, for each light point in front of the surface (and, with shadows on, not in shadow), Phong's two terms",
        section: "The model",
        hint: "ambient = k_a·C·A; for point in self.light_points(hit): l = unit vector to point.position; skip n·l ≤ 0; skip it when self.settings.shadows && self.in_shadow(hit, point.position); add phong(…, point.share).",
    },
    Blank {
        chapter: 4,
        test: "ch04_shadows",
        file: "src/shadows.rs",
        name: "in_shadow",
        what: "whether anything lies between the hit and the light: one shadow ray, any hit short of the light",
        section: "Where it ends: `t_max`",
        hint: "spawn_ray_to(hit, light, self.settings.offset) gives the ray and its range (t_max just short of the light); self.shadow_blocker(hit, light, &ray, range) asks the scene.",
    },
    Blank {
        chapter: 4,
        test: "ch04_shadows",
        file: "src/offset.rs",
        name: "offset_ray_origin",
        what: "where a ray leaving the hit along dir starts: the hit point moved off the surface, to the side dir goes, by its error bound",
        section: "Where it starts: shadow acne",
        hint: "Move the point along the geometric normal by the error bound's reach (|n|·error), flipped to the side of dir, then round each coordinate one ulp further away from the surface.",
    },
    Blank {
        chapter: 5,
        test: "ch05_reflection",
        file: "src/reflection.rs",
        name: "trace",
        what: "the colour seen along the ray: the first hit's direct light, plus k_r times what the reflected ray sees, plus k_t times what the refracted ray sees",
        section: "`trace()`",
        hint: "self.first_hit(ray, range, branch), else the sky; direct_illumination(&hit, −d); self.split(&hit, d, branch) gives k_r, k_t and the refracted direction; trace_secondary for each ray.",
    },
    Blank {
        chapter: 6,
        test: "ch06_refraction",
        file: "src/refraction.rs",
        name: "refract",
        what: "the refracted direction for a unit incident i, a unit normal n against it and η = η1/η2; None past the critical angle",
        section: "Snell's law in vector form",
        hint: "c1 = −n·i; c2² = 1 − η²(1 − c1²); below 0 is total internal reflection; t = η·i + (η·c1 − c2)·n.",
    },
    Blank {
        chapter: 6,
        test: "ch06_refraction",
        file: "src/refraction.rs",
        name: "fresnel_exact",
        what: "the share of light reflected at an interface, from Fresnel's equations for unpolarised light",
        section: "How much is reflected: Fresnel",
        hint: "With cos θt from cos_transmitted (None: all of it is reflected), r_s = (η1 cos θi − η2 cos θt)/(…+…), r_p likewise with the cosines swapped; R = (r_s² + r_p²)/2.",
    },
    Blank {
        chapter: 6,
        test: "ch06_refraction",
        file: "src/refraction.rs",
        name: "schlick",
        what: "Schlick's approximation of the reflected share",
        section: "How much is reflected: Fresnel",
        hint: "R0 = ((1 − η)/(1 + η))², R = R0 + (1 − R0)(1 − cos θ)⁵, with θ the angle on the side of the lower index (past the critical angle, R = 1).",
    },
    Blank {
        chapter: 7,
        test: "ch07_termination",
        file: "src/tracer.rs",
        name: "stops",
        what: "chapter 7's depth and weight rules: which, if either, stops a ray spawned from a ray at depth with this weight",
        section: "The three rules in `trace`",
        hint: "Depth first: depth ≥ max_depth stops it (Pruned::Depth); then the weight's largest channel below min_weight (Pruned::Weight).",
    },
    Blank {
        chapter: 7,
        test: "ch07_termination",
        file: "src/reflection.rs",
        name: "secondary",
        what: "the ray leaving the hit along dir and its branch, unless the material gives it nothing or the depth and weight rules stop it",
        section: "The three rules in `trace`",
        hint: "Material: with material_stop on, k == 0 spawns nothing. Then child = parent.child(kind, k) and self.stopped(parent, child); else spawn_ray(hit, dir, self.settings.offset).",
    },
];

/// The chapters the lab covers, with their test files, in order.
pub fn chapters() -> Vec<(u32, &'static str)> {
    let mut out: Vec<(u32, &'static str)> = Vec::new();
    for b in BLANKS {
        if out.last().map(|c| c.0) != Some(b.chapter) {
            out.push((b.chapter, b.test));
        }
    }
    out
}
