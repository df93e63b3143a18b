//! Chapter 9: an index per wavelength.
//!
//! The oracles: the glass makers' catalogues (η_d and V_d, printed beside the coefficients
//! the workbook uses), the prism formulas (minimum deviation, the thin prism), Snell's law in
//! closed form in the plane of a prism's section, the CIE's own statement that its
//! colour-matching functions have equal integrals (so an equal-energy spectrum sits at
//! x = y = 1/3), and the dominant wavelengths of sRGB's primaries found on the chromaticity
//! diagram.

mod common;

use common::{run_chapter, scratch_dir};
use glam::Vec3;
use whitted::camera::Camera;
use whitted::dispersion::spectrum::{self, CIE_1931, XYZ_TO_SRGB, cmf, mat_mul};
use whitted::dispersion::{
    self, BK7, BK7_CAUCHY, DIAMOND, Dispersion, FUSED_SILICA, Formula, LINE_C, LINE_D, LINE_F,
    Medium, RGB_WAVELENGTHS, SF11, WATER,
};
use whitted::ray::{Ray, RayKind};
use whitted::refraction::index::AIR;
use whitted::refraction::refract;
use whitted::scene::Material;
use whitted::scenes::dispersion::{APEX_DEGREES, ball, minimum_deviation, prism};
use whitted::tracer::{TraceSettings, Tracer};

const EXE: &str = env!("CARGO_BIN_EXE_ch09_dispersion");

#[test]
fn the_formulas_give_the_catalogues_indices_and_abbe_numbers() {
    // (medium, catalogue η_d, tolerance, catalogue V_d, tolerance): Schott's data sheets
    // print η_d to 5 decimals and V_d to 2, from the same Sellmeier coefficients; Malitson
    // and Daimon–Masumura give their fits' η_d and V_d to 4–5 and 2 digits. The tolerances
    // are the printed digits' half-unit plus f32's rounding (1e-7).
    let catalogue: [(&Medium, f32, f32, f32, f32); 4] = [
        (&BK7, 1.51680, 1e-5, 64.17, 0.01),
        (&SF11, 1.78472, 1e-5, 25.68, 0.01),
        (&FUSED_SILICA, 1.45846, 1e-5, 67.82, 0.01),
        (&WATER, 1.3334, 1e-4, 55.76, 0.05),
    ];
    for (m, n_d, tol_n, v_d, tol_v) in catalogue {
        let (n, v) = (m.index(LINE_D), m.abbe());
        assert!(
            (n - n_d).abs() <= tol_n,
            "{}: η_d = {n}, the catalogue says {n_d}: a Sellmeier coefficient is mistyped, or \
             the wavelength is not converted to micrometres",
            m.title
        );
        assert!(
            (v - v_d).abs() <= tol_v,
            "{}: V_d = {v}, the catalogue says {v_d}: check Medium::abbe's lines (d 587.56, F \
             486.13, C 656.27 nm)",
            m.title
        );
    }
    // Diamond: η_D at sodium's 589.3 nm is 2.417 in every gemmological table.
    let n = DIAMOND.index(589.3);
    assert!(
        (n - 2.417).abs() < 1e-3,
        "diamond η_D = {n}, expected 2.417"
    );
    // Glass disperses normally: the index falls as the wavelength grows, for every medium.
    for m in dispersion::MEDIA {
        let n: Vec<f32> = (0..=40).map(|i| m.index(380.0 + 10.0 * i as f32)).collect();
        assert!(
            n.windows(2).all(|w| w[1] < w[0]),
            "{}: the index must fall from violet to red: {n:?}",
            m.title
        );
    }
}

#[test]
fn cauchys_two_terms_follow_bk7s_sellmeier_formula_across_the_visible() {
    // The Cauchy fit is tabulated to 4–5 digits; across 400–700 nm it should stay within
    // about one unit of the 4th decimal of the Sellmeier formula it approximates (1.07e-4,
    // computed in f64; two terms cannot follow the curve closer). 1.5e-4 leaves room for
    // f32 and would catch a B off by 1 % (which moves the index at 400 nm by 2.6e-4).
    let worst = (400..=700)
        .map(|l| (BK7_CAUCHY.index(l as f32) - BK7.index(l as f32)).abs())
        .fold(0.0f32, f32::max);
    assert!(
        worst < 1.5e-4,
        "Cauchy's BK7 is {worst} from Sellmeier's: A or B is wrong (B is in μm²)"
    );
    // A constant index is Cauchy with B = 0: no dispersion, an infinite Abbe number.
    let flat = Formula::Cauchy { a: 1.5, b: 0.0 };
    assert_eq!(flat.index(400.0), flat.index(700.0));
}

/// The deviation of a ray that meets a prism of apex angle `apex` (radians) and index `n`
/// at `incidence` (radians from the first face's normal, tilted towards the apex), traced
/// through the library's own `refract` at both faces, in the plane of the section; `None`
/// when it cannot leave (total internal reflection at the second face).
fn deviation_through_refract(apex: f32, n: f32, incidence: f32) -> Option<f32> {
    let half = apex / 2.0;
    // Apex up; the first face's outward normal points up-left, the second's up-right.
    let n1 = Vec3::new(-half.cos(), half.sin(), 0.0);
    let n2 = Vec3::new(half.cos(), half.sin(), 0.0);
    let towards_apex = Vec3::new(half.sin(), half.cos(), 0.0);
    let d = (-n1 * incidence.cos() + towards_apex * incidence.sin()).normalize();
    let inside = refract(d, n1, 1.0 / n)?.normalize();
    let out = refract(inside, -n2, n)?.normalize();
    Some(angle(d, out))
}

/// The angle between two unit vectors, as atan2(|a × b|, a·b): accurate for small angles,
/// where acos of the dot product loses most of its digits in f32.
fn angle(a: Vec3, b: Vec3) -> f32 {
    a.cross(b).length().atan2(a.dot(b))
}

#[test]
fn minimum_deviation_found_by_sweeping_refract_matches_the_prism_formula() {
    // n(λ) = sin((A + δ_min)/2) / sin(A/2), so δ_min = 2·asin(n·sin(A/2)) − A. Sweep the
    // angle of incidence in steps of 0.01° and keep the least deviation: near the minimum δ
    // changes by (dθ)²·δ''/2 ≈ 1e-8 rad per step, and f32 rounding in refract adds ~1e-6
    // rad; 1e-4 rad (0.006°) holds both with room.
    let apex = APEX_DEGREES.to_radians();
    for lambda in [404.7, LINE_F, 546.1, LINE_D, LINE_C, 706.5] {
        for m in [&BK7, &SF11, &DIAMOND] {
            let n = m.index(lambda);
            let swept = (0..9000)
                .filter_map(|k| deviation_through_refract(apex, n, (k as f32 * 0.01).to_radians()))
                .fold(f32::INFINITY, f32::min);
            let formula = minimum_deviation(apex, n);
            if !formula.is_finite() {
                // Diamond: n·sin 30° > 1, so no ray gets through a 60° diamond prism.
                assert_eq!(swept, f32::INFINITY, "{} at {lambda} nm", m.title);
                continue;
            }
            // The formula's own n from the swept minimum.
            let n_back = ((apex + swept) / 2.0).sin() / (apex / 2.0).sin();
            assert!(
                (swept - formula).abs() < 1e-4 && (n_back - n).abs() < 1e-4,
                "{} at {lambda} nm: swept δ_min = {:.4}°, formula {:.4}° (n = {n}, from the \
                 sweep {n_back})",
                m.title,
                swept.to_degrees(),
                formula.to_degrees()
            );
        }
    }
}

#[test]
fn a_thin_prism_spreads_f_and_c_by_the_index_difference_times_the_apex() {
    // A thin prism deviates by δ ≈ (n − 1)·A, so the F and C rays leave (n_F − n_C)·A
    // apart. At normal incidence δ = asin(n·sin A) − A, whose next term makes the relative
    // error of the spread about (3n² − 1)·A²/6 (0.18 % for SF11 at A = 2°); at minimum
    // deviation it is (3n² − 1)·A²/24 (0.044 %). Here the rays come in at A/2 on the first
    // face, between the two: 0.086 % for SF11 (worked in f64). 0.5 % is the tolerance.
    let apex = 2f32.to_radians();
    for m in [&BK7, &SF11, &FUSED_SILICA] {
        let (n_f, n_c) = (m.index(LINE_F), m.index(LINE_C));
        let spread = deviation_through_refract(apex, n_f, apex / 2.0).unwrap()
            - deviation_through_refract(apex, n_c, apex / 2.0).unwrap();
        let thin = (n_f - n_c) * apex;
        assert!(
            ((spread - thin) / thin).abs() < 0.005,
            "{}: F and C leave {:.5}° apart; the thin-prism rule says {:.5}°",
            m.title,
            spread.to_degrees(),
            thin.to_degrees()
        );
    }
}

/// The primary ray through pixel `(x, y)` of `scene`'s camera at `w × h`.
fn primary(scene: &whitted::scene::Scene, (x, y): (u32, u32), (w, h): (u32, u32)) -> Ray {
    whitted::camera::Camera::new(&scene.camera, w, h)
        .expect("the chapter's camera")
        .primary_ray(x, y, 0)
}

/// Chapter 9's settings: depth 4.
const SETTINGS: TraceSettings = TraceSettings {
    max_depth: 4,
    ..TraceSettings::DEFAULT
};

#[test]
fn the_chapters_prism_bends_each_wavelength_as_snells_law_says() {
    // The oracle: Snell's law in vector form in f64, t = η·i + (η·c₁ − c₂)·n, applied to the
    // centre pixel's ray at the two faces the tracer found (their normals), with the index at
    // each ray's wavelength. The tracer's rays (f32, triangles, spawned from offset origins)
    // must leave in that direction within 1e-3° (f32 directions through two refractions,
    // about 1e-6 rad). The deviations the diagram prints must be the angles between the
    // white ray and those directions.
    let scene = prism(&SF11);
    let ray = primary(&scene, (320, 240), (640, 480));
    let mut tracer = Tracer::logging(&scene, SETTINGS);
    whitted::dispersive::trace(&mut tracer, Dispersion::Rgb, &ray);
    let nodes = &tracer.log.rays.as_ref().unwrap().nodes;
    let snell = |i: glam::DVec3, n: glam::DVec3, eta: f64| {
        let c1 = -n.dot(i);
        let c2 = (1.0 - eta * eta * (1.0 - c1 * c1)).sqrt();
        (eta * i + (eta * c1 - c2) * n).normalize()
    };
    let rows = whitted::diagram::dispersion::deviations(nodes);
    assert_eq!(
        rows.len(),
        3,
        "rgb mode splits the ray into three: {rows:?}"
    );
    let split = nodes.iter().enumerate().filter(|(_, n)| {
        n.kind == RayKind::Refraction && n.parent == Some(0) && n.wavelength.is_some()
    });
    for ((i, inside), (lambda, deviation)) in split.zip(&rows) {
        assert_eq!(inside.wavelength, Some(*lambda));
        let out = (nodes.iter())
            .find(|c| c.parent == Some(i) && c.kind == RayKind::Refraction)
            .expect("the ray leaves the prism");
        // The prism stands in air (index 1.0003, chapter 6's table): η is relative to it.
        let air = f64::from(
            scene.objects()[nodes[0].hit.unwrap().object]
                .material
                .outside_ior,
        );
        let n = f64::from(SF11.index(*lambda)) / air;
        let entry = nodes[0].hit.unwrap().normal.as_dvec3();
        let exit = inside.hit.unwrap().normal.as_dvec3();
        let d = ray.dir().as_dvec3();
        let expected = snell(snell(d, entry, 1.0 / n), -exit, n);
        let gap = angle(out.ray.dir(), expected.as_vec3()).to_degrees();
        assert!(
            gap < 1e-3,
            "at {lambda} nm the ray leaves {gap:.5}° from where Snell's law sends it: is the \
             index taken at the ray's wavelength at both faces?"
        );
        let want = angle(ray.dir(), out.ray.dir()).to_degrees();
        assert!(
            (deviation.unwrap() - want).abs() < 1e-4,
            "{lambda} nm: δ {deviation:?}, {want}"
        );
    }
    // Red bends least, blue most, and the d line's minimum deviation, 66.27° for SF11 in air
    // (2·asin(1.78472/1.0003 · sin 30°) − 60°), falls between green's and red's.
    let apex = APEX_DEGREES.to_radians();
    let d_line = minimum_deviation(apex, SF11.index(LINE_D) / AIR).to_degrees();
    let [r, g, b] = [0, 1, 2].map(|k| rows[k].1.unwrap());
    assert!(
        r < d_line && d_line < g && g < b,
        "δ red {r}, d line {d_line}, green {g}, blue {b}"
    );
}

/// Rays of `kind` at `depth` in a log.
fn count(nodes: &[whitted::raylog::RayNode], kind: RayKind, depth: u32) -> usize {
    nodes
        .iter()
        .filter(|n| n.kind == kind && n.depth == depth)
        .count()
}

#[test]
fn rgb_mode_grows_the_tree_threefold_at_the_first_dispersive_surface_and_not_again() {
    // A ray through the ball: with dispersion off, one refracted ray at the first hit;
    // with rgb, three, one per channel, each carrying its channel's wavelength and weight.
    // After the split every ray keeps its wavelength and takes the same kinds of step as the
    // one white ray did, so each deeper level holds exactly three times as many rays; the
    // first hit's reflected ray stays white and single.
    let scene = ball(&SF11);
    let ray = primary(&scene, (250, 200), (640, 480));
    let log = |mode| {
        let mut t = Tracer::logging(&scene, SETTINGS);
        whitted::dispersive::trace(&mut t, mode, &ray);
        t.log.rays.unwrap().nodes
    };
    let (off, rgb) = (log(Dispersion::Off), log(Dispersion::Rgb));
    assert_eq!(
        off[0].hit.map(|h| h.object),
        Some(1),
        "the ray must hit the ball"
    );
    assert_eq!(count(&off, RayKind::Refraction, 1), 1);
    assert_eq!(
        count(&rgb, RayKind::Refraction, 1),
        3,
        "rgb mode: one refracted ray per channel at the first dispersive surface"
    );
    assert_eq!(
        count(&rgb, RayKind::Reflection, 1),
        1,
        "the reflection stays white"
    );
    for depth in 2..=4 {
        for kind in [RayKind::Reflection, RayKind::Refraction] {
            assert_eq!(
                count(&rgb, kind, depth),
                3 * count(&off, kind, depth),
                "{kind:?} rays at depth {depth}: each wavelength's branch must grow as the \
                 white one did (a branch that split again would make more)"
            );
        }
    }
    for (i, n) in rgb.iter().enumerate() {
        if let (Some(lambda), Some(p)) = (n.wavelength, n.parent) {
            let parent = rgb[p].wavelength;
            assert!(
                parent.is_none() || parent == Some(lambda),
                "ray {i} has {lambda} nm but its parent {parent:?}: a ray split twice"
            );
            if parent.is_none() && n.kind != RayKind::Shadow {
                let channel = RGB_WAVELENGTHS.iter().position(|&l| l == lambda).unwrap();
                let w = n.weight;
                assert!(
                    w[channel] > 0.0 && (0..3).all(|c| c == channel || w[c] == 0.0),
                    "the {lambda} nm ray must carry channel {channel} alone: {w}"
                );
            }
        }
    }
}

#[test]
fn an_equal_energy_spectrum_is_the_white_point_of_the_cie_diagram() {
    // The CIE normalised x̄, ȳ, z̄ to equal integrals, so an equal-energy spectrum has
    // X = Y = Z: chromaticity (1/3, 1/3). Tabulated at 5 nm over 380–780 nm the integrals
    // agree to 1e-5 relative; 1e-3 is the tolerance.
    let xyz = spectrum::cumulative_xyz(780.0);
    let (x, y) = (xyz.x / xyz.element_sum(), xyz.y / xyz.element_sum());
    assert!(
        (x - 1.0 / 3.0).abs() < 1e-3 && (y - 1.0 / 3.0).abs() < 1e-3,
        "equal energy at ({x}, {y}), expected (1/3, 1/3): a row of the table is mistyped"
    );
    assert!(
        (xyz.y - 1.0).abs() < 1e-6,
        "Y is normalised to 1: {}",
        xyz.y
    );
    // In linear sRGB that is each row of the matrix summed (X = Y = Z = 1):
    // (3.2406 − 1.5372 − 0.4986, −0.9689 + 1.8758 + 0.0415, 0.0557 − 0.2040 + 1.0570).
    let by_hand = Vec3::new(1.2048, 0.9484, 0.9087);
    let balance = spectrum::balance();
    assert!(
        (balance - by_hand).abs().max_element() < 1e-3,
        "equal energy in sRGB is {balance}, by hand {by_hand}"
    );
    // Any partition of 380–780 nm into bands sums to white: what makes light that every
    // wavelength sees alike come back the colour it has with dispersion off.
    for n in [1, 3, 16, 100, 1024] {
        let sum: Vec3 = (0..n)
            .map(|i| Dispersion::Spectral(n).band(i, 0.5).weight)
            .sum();
        assert!(
            (sum - Vec3::ONE).abs().max_element() < 1e-4,
            "{n} bands sum to {sum}, not white"
        );
    }
}

#[test]
fn the_tabulated_colour_matching_functions_follow_an_independent_fit() {
    // Wyman, Sloan and Shirley, "Simple Analytic Approximations to the CIE XYZ Color
    // Matching Functions", JCGT 2(2), 2013: sums of piecewise Gaussians fitted to the CIE
    // 1931 functions. Their multi-lobe fit is within about 0.02 of the table everywhere,
    // so a mistyped entry (a digit out of place) shows as a larger gap.
    let g = |x: f32, mu: f32, s1: f32, s2: f32| {
        let s = if x < mu { s1 } else { s2 };
        (-0.5 * ((x - mu) / s).powi(2)).exp()
    };
    let fit = |l: f32| {
        Vec3::new(
            1.056 * g(l, 599.8, 37.9, 31.0) + 0.362 * g(l, 442.0, 16.0, 26.7)
                - 0.065 * g(l, 501.1, 20.4, 26.2),
            0.821 * g(l, 568.8, 46.9, 40.5) + 0.286 * g(l, 530.9, 16.3, 31.1),
            1.217 * g(l, 437.0, 11.8, 36.0) + 0.681 * g(l, 459.0, 26.0, 13.8),
        )
    };
    for (i, row) in CIE_1931.iter().enumerate() {
        let l = 380.0 + 5.0 * i as f32;
        let gap = (Vec3::from(*row) - fit(l)).abs().max_element();
        assert!(
            gap < 0.05,
            "at {l} nm the table says {row:?}, the fit {}",
            fit(l)
        );
    }
    assert_eq!(cmf(555.0).y, 1.0, "ȳ peaks at 1 at 555 nm");
}

#[test]
fn the_rgb_wavelengths_are_the_dominant_wavelengths_of_the_srgb_primaries() {
    // A colour's dominant wavelength: where the line from the white point through the colour
    // meets the spectrum locus. sRGB's primaries (0.64, 0.33), (0.30, 0.60), (0.15, 0.06) and
    // white D65 (0.3127, 0.3290) are in the sRGB standard; the locus is the chromaticity of
    // cmf(λ), searched in steps of 0.1 nm. 0.15 nm: the search step and the table's linear
    // interpolation.
    let white = glam::Vec2::new(0.3127, 0.3290);
    let chroma = |v: Vec3| glam::Vec2::new(v.x, v.y) / v.element_sum();
    for (primary, want) in [(0.64, 0.33), (0.30, 0.60), (0.15, 0.06)]
        .into_iter()
        .zip(RGB_WAVELENGTHS)
    {
        let dir = (glam::Vec2::from(primary) - white).normalize();
        let best = (0..4000)
            .map(|k| 380.0 + 0.1 * k as f32)
            .map(|l| (l, (chroma(cmf(l)) - white).normalize().dot(dir)))
            .fold((0.0, -1.0), |a, b| if b.1 > a.1 { b } else { a });
        assert!(
            (best.0 - want).abs() < 0.15,
            "the primary {primary:?}'s dominant wavelength is {} nm, RGB_WAVELENGTHS says {want}",
            best.0
        );
    }
    // And sRGB's matrix takes each primary's XYZ to a unit channel: a check of its rows.
    let xyz = |(x, y): (f32, f32)| Vec3::new(x / y, 1.0, (1.0 - x - y) / y);
    let red = mat_mul(&XYZ_TO_SRGB, xyz((0.64, 0.33)));
    assert!(
        red.y.abs() < 2e-3 && red.z.abs() < 2e-3,
        "red primary → {red}"
    );
}

/// Renders `scene` small, on one thread, with chapter 9's `trace()` under `mode`: linear
/// pixels.
fn render(scene: &whitted::scene::Scene, mode: Dispersion) -> Vec<Vec3> {
    let camera = whitted::camera::Camera::new(&scene.camera, 80, 60).unwrap();
    let tracer = Tracer::new(scene, SETTINGS);
    let options = whitted::render::RenderOptions {
        threads: 1,
        ..Default::default()
    };
    let trace = |t: &mut Tracer, r: &Ray| whitted::dispersive::trace(t, mode, r);
    whitted::render::compute_image(&camera, &tracer, &options, trace).pixels
}

#[test]
fn spectral_light_through_glass_of_one_index_is_the_image_with_dispersion_off() {
    // Glass whose index is the same at every wavelength (Cauchy with B = 0) bends every
    // band alike, and the bands' weights sum to white: spectral mode must give the image of
    // dispersion off, to the rounding of summing 16 weighted copies (1e-5 of the colour).
    static FLAT: Medium = Medium {
        name: "flat",
        title: "η = 1.7847 at every wavelength",
        formula: Formula::Cauchy { a: 1.78472, b: 0.0 },
    };
    let scene = ball(&FLAT);
    let off = render(&scene, Dispersion::Off);
    let spectral = render(&scene, Dispersion::Spectral(16));
    let worst = (off.iter().zip(&spectral))
        .map(|(a, b)| ((*a - *b).abs() / a.max(Vec3::splat(1e-3))).max_element())
        .fold(0.0f32, f32::max);
    assert!(
        worst < 1e-4,
        "spectral differs from off by {worst} (relative) with no dispersion: the band weights \
         do not sum to white, or the reflected ray is weighted wrongly"
    );
    // And dispersion off refracts a dispersive material with its d-line index: the same
    // image as chapter 6's dielectric of that index.
    let dispersive = Material::dispersive(&SF11);
    assert_eq!(dispersive.ior, SF11.index(LINE_D));
    let prism_off = render(&prism(&SF11), Dispersion::Off);
    let mut plain = prism(&SF11);
    for o in plain.objects_mut() {
        o.material.medium = None;
    }
    assert!(
        prism_off == render(&plain, Dispersion::Off),
        "with dispersion off the medium must not matter"
    );
}

#[test]
fn the_probe_ray_tree_names_each_wavelength_where_it_splits() {
    // The ray tree `--explain` prints for the prism's centre pixel in rgb mode, keyed by
    // place: P, then P.T[611.5nm] … for the three split rays, each with its own subtree.
    // Reviewed by eye: the three split rays carry (k,0,0), (0,k,0), (0,0,k); each leaves
    // the prism at its own angle; the reflected ray P.R stays white.
    let run = run_chapter(
        EXE,
        &[
            "--quiet",
            "--dispersion",
            "rgb",
            "--explain",
            "160,120",
            "--width",
            "320",
            "--height",
            "240",
            "--out",
            &scratch_dir("ch09_explain").join("i.png").to_string_lossy(),
        ],
    );
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let text = String::from_utf8_lossy(&run.stdout);
    for key in ["P.T[611.5nm]", "P.T[549.1nm]", "P.T[464.3nm]", "P.R "] {
        assert!(
            text.contains(key),
            "the ray tree should name {key}:\n{text}"
        );
    }
    let keys: Vec<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .filter(|k| k.starts_with('P') && !k.contains(".S"))
        .collect();
    insta::assert_snapshot!(keys.join("\n"));
}

#[test]
fn bad_dispersion_arguments_get_one_line_exit_2_and_no_file() {
    let dir = scratch_dir("ch09_bad");
    let out = dir.join("x.png");
    let cases: [(&[&str], &str); 6] = [
        (&["--wavelengths", "0"], "--wavelengths"),
        (&["--wavelengths", "1025"], "--wavelengths"),
        (&["--wavelengths", "many"], "--wavelengths"),
        (&["--material", "unobtainium"], "--material expects one of"),
        (
            &["--dispersion", "rgb", "--wavelengths", "8"],
            "spectral only",
        ),
        (&["--dispersion", "prismatic"], "--dispersion expects"),
    ];
    for (args, says) in cases {
        common::assert_refused(EXE, &out, args, says);
    }
    let ch06 = env!("CARGO_BIN_EXE_ch06_refraction");
    let run = run_chapter(ch06, &["--dispersion", "rgb"]);
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2));
    assert!(err.contains("arrives in ch09_dispersion"), "{err}");
    // --help names every material --material accepts.
    let help = String::from_utf8_lossy(&run_chapter(EXE, &["--help"]).stdout).into_owned();
    for m in dispersion::MEDIA {
        assert!(
            help.contains(m.name),
            "--help should list {}: {help}",
            m.name
        );
    }
    // And a good run says in its JSON summary how light was split.
    let run = run_chapter(
        EXE,
        &[
            "--quiet",
            "--json",
            "--width",
            "16",
            "--height",
            "12",
            "--dispersion",
            "rgb",
            "--out",
            out.to_str().unwrap(),
        ],
    );
    let json = String::from_utf8_lossy(&run.stdout);
    assert!(
        json.contains("\"dispersion\":{\"mode\":\"rgb\",\"rays_per_split\":3}"),
        "{json}"
    );
}

#[test]
fn a_catalogue_index_is_relative_to_air_and_is_not_divided_by_it_again() {
    // SCHOTT's indices are relative to air: for SF11 in air the ratio Snell's law needs is
    // η_d = 1.78472 itself, and a 60° prism crossed symmetrically deviates the d line by
    // δ_min = 2·asin(η_d·sin 30°) − 60° = 66.3408° (f64 below). With air counted again as
    // 1.0003 it would be 66.27°. Follow the prism scene's central ray through both faces
    // with the scene's own materials and chapter 6's refract, and measure the deviation.
    let n_d = 1.78472f64;
    assert!(
        (f64::from(SF11.index(LINE_D)) - n_d).abs() < 1e-4,
        "SF11's index at the d line (587.56 nm) is {}, the catalogue's {n_d}: the formulas \
         take λ in micrometres (Formula::index)",
        SF11.index(LINE_D)
    );
    let expected = (2.0 * (n_d * 0.5).asin() - std::f64::consts::FRAC_PI_3).to_degrees();
    let scene = prism(&SF11);
    let glass = scene
        .objects()
        .iter()
        .find(|o| o.name == "prism")
        .expect("the prism");
    assert_eq!(
        glass.material.ior / glass.material.outside_ior,
        SF11.index(LINE_D),
        "a dispersive material in air refracts with the catalogue's index itself \
         (outside index 1, not air's 1.0003 again)"
    );
    let (w, h) = (321, 241);
    let mut r = Camera::new(&scene.camera, w, h)
        .expect("the chapter's camera")
        .ray_at(w as f32 / 2.0, h as f32 / 2.0);
    let start = r.dir();
    for face in ["in", "out"] {
        let hit = scene
            .closest_hit(&r, whitted::ray::TRange::FORWARD.after(1e-3))
            .unwrap_or_else(|| panic!("the central ray must meet the prism's {face} face"));
        let m = &scene.objects()[hit.object].material;
        let (n, eta) =
            whitted::refraction::interface(hit.normal, hit.front_face, m.ior, m.outside_ior);
        let d = refract(r.dir(), n, eta).expect("no total internal reflection at δ_min");
        r = Ray::new(hit.point, d).expect("a direction");
    }
    let deviation = f64::from(start.dot(r.dir()).clamp(-1.0, 1.0))
        .acos()
        .to_degrees();
    assert!(
        (deviation - expected).abs() < 0.01,
        "SF11's 60° prism deviates the d line by {deviation:.3}°, the catalogue's index gives \
         {expected:.3}° (66.27° would mean the index was divided by air's 1.0003 twice)"
    );
}
