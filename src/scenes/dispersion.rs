//! Chapter 9's scenes: a prism fanning a lamp's light into a spectrum, and a ball of glass or
//! diamond showing fire.

use glam::Vec3;

use crate::camera::CameraSettings;
use crate::dispersion::{LINE_D, Medium, SF11};
use crate::mesh::Mesh;
use crate::scene::{Material, Scene};

/// The prism's apex angle, in degrees: an equilateral prism, as in Newton's experiment.
pub const APEX_DEGREES: f32 = 60.0;

/// Minimum deviation of a prism of apex angle `apex` (radians) and index `n`:
/// `δ = 2·asin(n·sin(A/2)) − A` (the ray crosses the prism parallel to its base).
pub fn minimum_deviation(apex: f32, n: f32) -> f32 {
    2.0 * (n * (apex / 2.0).sin()).asin() - apex
}

/// Chapter 9: an equilateral prism of `medium` on a dark floor. The camera's central ray
/// crosses the prism at minimum deviation for the d line (587.6 nm); a narrow upright lamp, a "slit", stands where that ray comes out, 6
/// units on, facing it. Nothing else is bright: the camera sees the slit only through the
/// prism, its light fanned out by wavelength.
pub fn prism(medium: &'static Medium) -> Scene {
    let apex = APEX_DEGREES.to_radians();
    // The prism stands in air, and the catalogue's index is already relative to air.
    let delta = minimum_deviation(apex, medium.index(LINE_D));
    // The section in its own frame (p along the base, q towards the apex), centred on its
    // centroid: a ray along (cos δ/2, sin δ/2) crosses it at minimum deviation, parallel to
    // the base, and leaves along (cos δ/2, −sin δ/2).
    let h = 3f32.sqrt();
    let local = [(-1.0, -h / 3.0), (1.0, -h / 3.0), (0.0, 2.0 * h / 3.0)];
    // Turn that frame so that the incoming ray is the camera's, −z.
    let phi = -std::f32::consts::FRAC_PI_2 - delta / 2.0;
    let (s, c) = phi.sin_cos();
    let world = |(p, q): (f32, f32)| (p * c - q * s, p * s + q * c);
    let out = world(((delta / 2.0).cos(), -(delta / 2.0).sin()));
    let out = Vec3::new(out.0, 0.0, out.1);
    // The path at minimum deviation through the middle of the section: in at (−2/3, 0) on one
    // face, across parallel to the base, out at (2/3, 0) on the other.
    let (bottom, top) = (0.01, 4.0); // 0.01 above the floor: a face in its plane would tie
    let height = 1.25;
    let point = |(p, q)| {
        let (x, z) = world((p, q));
        Vec3::new(x, height, z)
    };
    let (entry, exit) = (point((-2.0 / 3.0, 0.0)), point((2.0 / 3.0, 0.0)));
    let camera = CameraSettings::look_at(entry + Vec3::new(0.0, 0.0, 7.0), entry, 30.0);
    // The slit: 0.06 wide and 2.3 high, 6 units along the ray that leaves the prism.
    let across = Vec3::Y.cross(out).normalize() * 0.03;
    let at = exit + out * 6.0;
    let up = Vec3::Y;
    let slit = Mesh::quad([
        at - across - 1.15 * up,
        at + across - 1.15 * up,
        at + across + 1.15 * up,
        at - across + 1.15 * up,
    ]);
    let mut scene = Scene::new(camera, Vec3::splat(0.005));
    scene = scene.with(
        "floor",
        crate::intersection::Shape::plane(Vec3::ZERO, Vec3::Y),
        Material::matte(Vec3::splat(0.03)).checkered(Vec3::splat(0.012), 0.5),
    );
    let scene = scene.with_mesh(
        "prism",
        &Mesh::prism(local.map(world), bottom, top),
        Material::dispersive(medium),
    );
    let scene = scene.with_mesh("slit", &slit, Material::lamp(8.0));
    scene.with_light(Vec3::new(-3.0, 6.0, 5.0), Vec3::splat(0.5))
}

/// Chapter 9: a ball of `medium` on a black and white checkerboard, with a row of small
/// lamps behind it. Light bent through the ball shows the checks and the lamps with
/// coloured edges, strongest near the rim where the ball bends light most: a cut
/// diamond's "fire" is the same spreading, from flat faces.
pub fn ball(medium: &'static Medium) -> Scene {
    let camera = CameraSettings::look_at(Vec3::new(0.0, 1.6, 5.5), Vec3::new(0.0, 1.0, 0.0), 35.0);
    let mut scene = Scene::new(camera, Vec3::splat(0.03))
        .with(
            "floor",
            crate::intersection::Shape::plane(Vec3::ZERO, Vec3::Y),
            Material::matte(Vec3::splat(0.9)).checkered(Vec3::splat(0.02), 0.4),
        )
        .with(
            "ball",
            // Left of the view's centre: the centre pixel's ray (the diagram's) crosses the
            // ball off its axis and is bent, and spread.
            crate::intersection::Shape::sphere(Vec3::new(-0.45, 1.0, 0.0), 1.0),
            Material::dispersive(medium),
        );
    // A row of small lamps behind the ball, at the height of its centre: seen through it,
    // each is bent by the ball and spread into colours near its rim.
    for k in 0..9 {
        let x = -2.4 + 0.6 * k as f32;
        scene = scene.with(
            &format!("lamp {k}"),
            crate::intersection::Shape::sphere(
                Vec3::new(x, 1.0 + 0.15 * (k % 2) as f32, -3.0),
                0.08,
            ),
            Material::lamp(8.0),
        );
    }
    scene
        .with_light(Vec3::new(-3.0, 6.0, 4.0), Vec3::splat(0.8))
        .with_light(Vec3::new(4.0, 5.0, 1.0), Vec3::splat(0.3))
}

/// The prism of SF11 flint glass, chapter 9's default scene.
pub fn sf11_prism() -> Scene {
    prism(&SF11)
}

/// The ball of SF11 flint glass.
pub fn sf11_ball() -> Scene {
    ball(&SF11)
}
