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
        name: "roots_closest_approach",
        what: "both roots t0 ≤ t1 of the ray–sphere quadratic, from the ray's closest approach to the centre; None when the line misses",
        section: "The stable form",
        hint: "f = o − centre, b = f·d (half the textbook b: d is unit); Δ = r² − |f − b·d|², a miss below 0; c = |f|² − r² (in f64: c is small for a huge sphere); q = −(b + √Δ with b's sign), the roots are c/q and q, smaller first (q = 0: no root but t = 0).",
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
        hint: "d = |n|·error, with n the geometric normal taken component by component (hit.geometric.abs().dot(hit.error)); push the point by d·n, or by −d·n when dir goes under the surface (dir·n < 0); then round each coordinate one ulp further the way it was pushed (next_up, next_down).",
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
        chapter: 5,
        test: "ch05_reflection",
        file: "src/reflection.rs",
        name: "secondary",
        what: "the ray leaving the hit along dir and its branch, unless the material gives it nothing or the stopping rules stop it",
        section: "When it stops",
        hint: "Material: with material_stop on, k == 0 spawns nothing. Then child = parent.child(kind, k); self.stopped(parent, child) asks the depth and weight rules (and notes a stopped ray); else spawn_ray(hit, dir, self.settings.offset).",
    },
    Blank {
        chapter: 5,
        test: "ch05_reflection",
        file: "src/tracer.rs",
        name: "too_deep",
        what: "the fixed depth: whether a ray spawned from a ray at this depth would be deeper than max_depth allows",
        section: "When it stops",
        hint: "The primary ray is depth 0; depth N allows N bounces, so a ray from depth N is one too many.",
    },
    Blank {
        chapter: 5,
        test: "ch05_reflection",
        file: "src/ray.rs",
        name: "child",
        what: "the branch of a ray of kind `kind` spawned from this one with the factor k: one level deeper, and its weight the product of the k's from the eye",
        section: "`trace()`",
        hint: "depth + 1; weight = self.weight · k, per channel (not k alone: the weight is what the ray can still add to the pixel); the wavelength carries over.",
    },
    Blank {
        chapter: 6,
        test: "ch06_refraction",
        file: "src/refraction.rs",
        name: "refract",
        what: "the refracted direction for a unit incident i, a unit normal n against it and η = η1/η2; None past the critical angle",
        section: "Snell's law in vector form",
        hint: "c1 = −n·i; c2 = cos_transmitted(c1, eta), which is None past the critical angle (total internal reflection: return None too); t = η·i + (η·c1 − c2)·n.",
    },
    Blank {
        chapter: 6,
        test: "ch06_refraction",
        file: "src/refraction.rs",
        name: "fresnel_exact",
        what: "the share of light reflected at an interface, from Fresnel's equations for unpolarised light",
        section: "How much is reflected: Fresnel",
        hint: "First fresnel_cosine(cos_i, eta) (None: R = 1); at η = 1 there is no interface, R = 0; cos_t = cos_transmitted(cos_i, eta) (None: R = 1). Divided through by η2: r_s = (η·cos_i − cos_t)/(η·cos_i + cos_t), r_p = (η·cos_t − cos_i)/(η·cos_t + cos_i); R = (r_s² + r_p²)/2.",
    },
    Blank {
        chapter: 6,
        test: "ch06_refraction",
        file: "src/refraction.rs",
        name: "schlick",
        what: "Schlick's approximation of the reflected share",
        section: "How much is reflected: Fresnel",
        hint: "First fresnel_cosine(cos_i, eta) (None: R = 1), and R = 0 at η = 1. R0 = ((1 − η)/(1 + η))²; R = R0 + (1 − R0)(1 − cos θ)⁵ with θ the angle on the side of the lower index: leaving the denser medium (η > 1) that is cos_transmitted (None: R = 1).",
    },
    Blank {
        chapter: 7,
        test: "ch07_termination",
        file: "src/tracer.rs",
        name: "too_light",
        what: "chapter 7's weight rule: whether a ray of this weight could change the pixel too little to be traced",
        section: "The three rules in `trace`",
        hint: "The weight is the product of the k's from the eye, per channel; compare its largest channel with min_weight (below it: too light).",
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
