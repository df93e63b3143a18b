//! Chapter 12: Whitted's 1980 illumination model beside the workbook's `trace()`.
//!
//! The oracles: the paper's equation evaluated by hand at a point whose angles are chosen
//! (60° to the light, so 30° to the half-way vector), Fresnel's equations for glass of
//! index 1.5, Snell's critical angle, and the paper's own statement that `k_s` and `k_t` are
//! constants of the material.

mod common;

use glam::Vec3;
use whitted::camera::{Camera, CameraSettings};
use whitted::intersection::Shape;
use whitted::light::Sky;
use whitted::ray::{Branch, Ray, RayKind, TRange};
use whitted::raylog::RayLog;
use whitted::scene::{Material, Scene};
use whitted::scenes::whitted1980::{GLASS, whitted1980};
use whitted::tracer::{TraceSettings, Tracer};
use whitted::whitted1980::{Model, settings, trace_paper, trace_whitted1980};

/// A scene of one sphere of `material` at the origin (radius 1) under a black sky, lit by
/// `lights`, with the ambient light `ambient`.
fn one_sphere(material: Material, lights: &[(Vec3, Vec3)], ambient: Vec3) -> Scene {
    let camera = CameraSettings::look_at(Vec3::new(0.0, 0.0, 5.0), Vec3::ZERO, 40.0);
    let mut scene =
        Scene::new(camera, Vec3::ZERO).with("ball", Shape::sphere(Vec3::ZERO, 1.0), material);
    for &(position, color) in lights {
        scene = scene.with_light(position, color);
    }
    scene.ambient = ambient;
    scene.sky = Sky::Uniform(Vec3::ZERO);
    scene
}

/// The colour of `ray` and the rays it spawned, under `model`.
fn traced(scene: &Scene, model: Model, ray: &Ray) -> (Vec3, RayLog) {
    let s = TraceSettings {
        offset: model.offset(),
        max_depth: 6,
        ..TraceSettings::DEFAULT
    };
    let mut tracer = Tracer::logging(scene, s);
    let color = match model {
        Model::Paper => trace_whitted1980(&mut tracer, ray, TRange::FORWARD, Branch::PRIMARY),
        Model::Workbook => tracer.trace(ray, TRange::FORWARD, Branch::PRIMARY),
    };
    (
        color,
        tracer.log.rays.expect("a logging tracer keeps its rays"),
    )
}

/// The weight of the first ray of `kind` spawned by the first ray (`None`: not spawned).
fn child_weight(log: &RayLog, kind: RayKind) -> Option<f32> {
    (log.nodes.iter())
        .find(|n| n.parent == Some(0) && n.kind == kind)
        .map(|n| n.weight.max_element())
}

#[test]
fn at_a_lit_point_the_paper_sums_its_terms_with_the_half_way_highlight() {
    // The eye looks straight at the ball's nearest point (0, 0, 1): N = V = +z. The light
    // is 10 units away at 60° from N in the y–z plane, so N·L = cos 60° = 1/2, and the
    // half-way vector L' lies at 30°: N·L' = cos 30°. The mirror ray goes back to the eye
    // and meets only the black sky (S = 0); the ball is opaque (no T).
    //   I = k_a·C·A + (k_d·C·(N·L) + k_s·(N·L')^n)·I_light
    // The workbook's highlight is (R·V)^n, with R the light's mirror image: R·V = cos 60°.
    let (k_a, k_d, k_s, n) = (0.2f64, 0.7, 0.3, 10.0);
    let c = [0.6f64, 0.5, 0.4];
    let (ambient, light) = (0.5f64, [1.0f64, 0.8, 0.6]);
    let material = Material {
        ambient: k_a as f32,
        diffuse: k_d as f32,
        specular: k_s as f32,
        shininess: n as f32,
        ..Material::matte(Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32))
    };
    let sixty = 60f64.to_radians();
    let at = Vec3::new(
        0.0,
        10.0 * sixty.sin() as f32,
        1.0 + 10.0 * sixty.cos() as f32,
    );
    let l = Vec3::new(light[0] as f32, light[1] as f32, light[2] as f32);
    let scene = one_sphere(material, &[(at, l)], Vec3::splat(ambient as f32));
    let ray = Ray::from_unit(Vec3::new(0.0, 0.0, 5.0), -Vec3::Z);
    let expected = |highlight: f64| -> [f64; 3] {
        std::array::from_fn(|i| {
            k_a * c[i] * ambient + (k_d * c[i] * 0.5 + k_s * highlight) * light[i]
        })
    };
    let paper = expected(30f64.to_radians().cos().powf(n));
    let workbook = expected(sixty.cos().powf(n));
    for (model, want) in [(Model::Paper, paper), (Model::Workbook, workbook)] {
        let (got, _) = traced(&scene, model, &ray);
        for i in 0..3 {
            assert!(
                (f64::from(got[i]) - want[i]).abs() < 1e-5,
                "{model:?}: channel {i} is {}, the paper's equation gives {} (is the highlight \
                 (N·L')^n for the paper and (R·V)^n for the workbook?)",
                got[i],
                want[i]
            );
        }
    }
    // At n = 10 the half-way highlight is 0.237 and the Phong one 0.001: the paper's is
    // the broader, as the page says.
    assert!(paper[0] - workbook[0] > 0.3 * 0.23);
}

/// Fresnel's reflectance of unpolarised light going from air into glass of index `eta` at
/// `theta` (radians): the mean of the s and p reflectances.
fn fresnel(theta: f64, eta: f64) -> f64 {
    let (ci, si) = (theta.cos(), theta.sin());
    let ct = (1.0 - (si / eta).powi(2)).sqrt();
    let rs = ((ci - eta * ct) / (ci + eta * ct)).powi(2);
    let rp = ((ct - eta * ci) / (ct + eta * ci)).powi(2);
    (rs + rp) / 2.0
}

#[test]
fn at_glass_the_papers_weights_are_constants_and_the_workbooks_are_fresnels() {
    // A ray parallel to −z at height b = sin θ meets the unit ball at incidence θ. The
    // paper weights the reflected ray by k_s = 0.2 and the refracted one by k_t = 0.8 at
    // every angle; the workbook splits the glass's 0.8 by Fresnel's R(θ), 0.8·R and
    // 0.8·(1 − R): R is 0.04 head on (((1.5 − 1)/(1.5 + 1))²) and about 0.39 at 80°.
    let scene = one_sphere(GLASS, &[], Vec3::ZERO);
    for degrees in [0.0f64, 45.0, 80.0] {
        let theta = degrees.to_radians();
        let ray = Ray::from_unit(Vec3::new(theta.sin() as f32, 0.0, 5.0), -Vec3::Z);
        let r = fresnel(theta, 1.5);
        let cases = [
            (Model::Paper, 0.2, 0.8),
            (Model::Workbook, 0.8 * r, 0.8 * (1.0 - r)),
        ];
        for (model, want_r, want_t) in cases {
            let (_, log) = traced(&scene, model, &ray);
            let got_r = child_weight(&log, RayKind::Reflection).unwrap_or(0.0);
            let got_t = child_weight(&log, RayKind::Refraction).unwrap_or(0.0);
            assert!(
                (f64::from(got_r) - want_r).abs() < 1e-4
                    && (f64::from(got_t) - want_t).abs() < 1e-4,
                "{model:?} at {degrees}°: reflected {got_r}, refracted {got_t}; expected \
                 {want_r:.4} and {want_t:.4}"
            );
        }
    }
}

#[test]
fn past_the_critical_angle_the_paper_loses_t_and_the_workbook_reflects_it_all() {
    // From (0, 0.8, 0) inside the ball along +x, the ray meets the wall at (0.6, 0.8, 0),
    // where cos θ = 0.6: θ = 53.1°, past glass's critical angle asin(1/1.5) = 41.8°. There
    // is no refracted direction P: the paper's T adds nothing and it reflects only
    // k_s = 0.2; the workbook reflects all of the transmitted light, 0.8.
    let scene = one_sphere(GLASS, &[], Vec3::ZERO);
    let ray = Ray::from_unit(Vec3::new(0.0, 0.8, 0.0), Vec3::X);
    for (model, want) in [(Model::Paper, 0.2), (Model::Workbook, 0.8)] {
        let (_, log) = traced(&scene, model, &ray);
        let reflected = child_weight(&log, RayKind::Reflection);
        let refracted = child_weight(&log, RayKind::Refraction);
        assert!(
            reflected.is_some_and(|w| (w - want).abs() < 1e-6) && refracted.is_none(),
            "{model:?} under total internal reflection: reflected {reflected:?} (expected \
             {want}), refracted {refracted:?} (expected none)"
        );
    }
}

#[test]
fn where_the_eye_sees_the_floor_both_models_agree() {
    // The floor has no highlight and mirrors nothing, so both models give it I_a plus
    // Lambert's term with the same shadow rays: any difference there is a broken I_a or
    // k_d Σ (N·L_j). Both run with the error-bound offsets so that only the shading is
    // compared; every 8th pixel of the chapter's 640×480 view.
    let scene = whitted1980();
    let camera = Camera::new(&scene.camera, 640, 480).expect("the chapter's camera");
    let floor = (scene.objects().iter())
        .position(|o| o.name == "floor")
        .expect("a floor");
    let s = TraceSettings {
        offset: Model::Workbook.offset(),
        ..settings()
    };
    let (mut compared, mut worst) = (0, 0.0f32);
    for y in (0..480).step_by(8) {
        for x in (0..640).step_by(8) {
            let ray = camera.primary_ray(x, y, 0);
            let first = scene.closest_hit(&ray, TRange::FORWARD);
            if first.is_none_or(|h| h.object != floor) {
                continue;
            }
            let paper = trace_paper(&mut Tracer::new(&scene, s), &ray);
            let workbook = Tracer::new(&scene, s).trace_primary(&ray);
            worst = worst.max((paper - workbook).abs().max_element());
            compared += 1;
        }
    }
    assert!(compared > 1000, "{compared} floor pixels compared");
    assert!(
        worst < 1e-6,
        "on the floor the models differ by {worst}: the paper's I_a and k_d Σ (N·L_j) must \
         be the workbook's ambient and Lambert terms"
    );
}

const EXE: &str = env!("CARGO_BIN_EXE_ch12_whitted1980");

#[test]
fn bad_model_arguments_get_one_line_exit_2_and_no_file() {
    use common::{assert_refused, scratch_dir};
    let dir = scratch_dir("ch12_bad");
    let out = dir.join("x.png");
    let cases: [(&[&str], &str); 4] = [
        (&["--model", "1979"], "--model"),
        (&["--model"], "needs a value"),
        (&["--fresnel", "schlick"], "is not used by ch12_whitted1980"),
        (&["--model", "paper", "--model", "workbook"], "given twice"),
    ];
    for (args, says) in cases {
        assert_refused(EXE, &out, args, says);
    }
    // An earlier chapter says where --model arrives.
    let ch06 = env!("CARGO_BIN_EXE_ch06_refraction");
    assert_refused(ch06, &out, &["--model", "paper"], "ch12_whitted1980");
}
