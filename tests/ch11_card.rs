//! Chapter 11: the business card, rebuilt from the workbook's parts.
//!
//! The oracles: the card's own facts as the course prints them (its rows of bits, its
//! camera vectors, its sky and checker formulas, its `13 + Σ 3.5·colour` bytes), glibc's
//! `rand()` (the outputs any C program on Linux prints), and the sRGB curve's inverse.

mod common;

use glam::Vec3;
use whitted::camera::Camera;
use whitted::card::{checker, display_to_linear, wrap_to_byte};
use whitted::output::{encode_channel, srgb_to_linear};
use whitted::random::CRand;
use whitted::scenes::card::{EYE, LOOK, PITCH, ROWS, card, field_of_view, sphere_centres};

#[test]
fn the_spheres_stand_where_the_bits_say_and_spell_aek() {
    // Bit k of row j puts a sphere at (k, 0, j + 4). Drawn with row 8 on top and bit 18 on
    // the left (the camera looks along −y with +x on its left), the bits spell "aek".
    let centres = sphere_centres();
    let rows: Vec<String> = (0..9)
        .rev()
        .map(|j| {
            (0..19)
                .rev()
                .map(|k| {
                    let here = Vec3::new(k as f32, 0.0, j as f32 + 4.0);
                    if centres.contains(&here) { '#' } else { '.' }
                })
                .collect()
        })
        .collect();
    let aek = [
        "..............#....",
        "..............#....",
        ".###....###...#....",
        "....#..#...#..#...#",
        "....#..#...#..#..#.",
        ".####..#####..#.#..",
        "#...#..#......##...",
        "#...#..#......#.#..",
        ".####...###...#..#.",
    ];
    assert_eq!(rows, aek, "the spheres must spell the card's \"aek\"");
    // One sphere per set bit: 49 in all.
    let bits: u32 = ROWS.iter().map(|r| r.count_ones()).sum();
    assert_eq!((centres.len(), bits), (49, 49), "one sphere per bit");
    // The scene: the floor and the 49 spheres, radius 1.
    assert_eq!(card().objects().len(), 50, "a floor and 49 spheres");
}

#[test]
fn the_sky_fades_from_the_horizon_to_black_overhead() {
    // (0.7, 0.6, 1)·(1 − d_z)⁴: the colour itself at the horizon (d_z = 0), nothing
    // straight up (d_z = 1), 1/16 of it at 30° up (d_z = 1/2).
    let sky = card().sky;
    let horizon = Vec3::new(0.7, 0.6, 1.0);
    let cases = [
        (Vec3::X, horizon),
        (Vec3::Z, Vec3::ZERO),
        (Vec3::new(0.75f32.sqrt(), 0.0, 0.5), horizon / 16.0),
    ];
    for (dir, want) in cases {
        let got = sky.color(dir);
        assert!(
            (got - want).abs().max_element() < 1e-6,
            "the sky along {dir}: {got}, the card's formula says {want}"
        );
    }
}

#[test]
fn the_floor_is_the_cards_checker_of_side_five() {
    // 0.2·p, then ⌈x⌉ + ⌈y⌉: odd is red (3, 1, 1), even white (3, 3, 3).
    let red = Vec3::new(3.0, 1.0, 1.0);
    let white = Vec3::splat(3.0);
    for (p, want) in [
        (Vec3::new(0.5, 0.5, 0.0), white),   // ⌈0.1⌉ + ⌈0.1⌉ = 2
        (Vec3::new(5.5, 0.5, 0.0), red),     // ⌈1.1⌉ + ⌈0.1⌉ = 3
        (Vec3::new(-0.5, 0.5, 0.0), red),    // ⌈−0.1⌉ + ⌈0.1⌉ = 0 + 1
        (Vec3::new(-5.5, -5.5, 0.0), white), // −1 + −1
    ] {
        assert_eq!(checker(p), want, "the floor at {p}");
    }
}

#[test]
fn the_cards_generator_is_glibcs_rand() {
    // What `rand()` returns on Linux (glibc) with no srand, and after srand(7).
    let mut g = CRand::new(1);
    let first: Vec<u32> = (0..5).map(|_| g.next_u31()).collect();
    assert_eq!(
        first,
        [1804289383, 846930886, 1681692777, 1714636915, 1957747793],
        "glibc's rand() from seed 1"
    );
    let mut g = CRand::new(7);
    let seven: Vec<u32> = (0..3).map(|_| g.next_u31()).collect();
    assert_eq!(seven, [1045618677, 1863967299, 1272579899], "srand(7)");
    // R() = rand()/RAND_MAX stays in [0, 1].
    let mut g = CRand::new(3);
    assert!((0..10_000).all(|_| (0.0..=1.0).contains(&g.next_f32())));
}

#[test]
fn the_workbooks_camera_makes_the_cards_rays() {
    // The card: g = normalize(−6, −16, 0), a = normalize(z × g)·0.002,
    // b = normalize(g × a)·0.002, c = (a + b)·(−256) + g; card pixel (x, y) with offsets
    // (u, v) looks along a·(x + u) + b·(y + v) + c. It writes x and y from 511 down, so
    // its pixel (x, y) is the workbook's column 511 − x, row 511 − y. Through the lens
    // centre (no lens offset) the two directions must agree.
    let g = LOOK.normalize();
    let a = Vec3::Z.cross(g).normalize() * PITCH;
    let b = g.cross(a).normalize() * PITCH;
    let c = (a + b) * -256.0 + g;
    let camera = Camera::new(&card().camera, 512, 512).expect("the card's camera");
    for (x, y, u, v) in [
        (0u32, 0u32, 0.5f32, 0.5f32),
        (511, 511, 0.1, 0.9),
        (300, 17, 0.7, 0.2),
    ] {
        let card_dir = (a * (x as f32 + u) + b * (y as f32 + v) + c).normalize();
        let ray =
            whitted::card::card_ray(&camera, (511 - x, 511 - y), (u, v), glam::DVec2::splat(0.5));
        assert!(
            (ray.dir() - card_dir).length() < 1e-5 && (ray.origin() - EYE).length() < 1e-6,
            "card pixel ({x}, {y}) + ({u}, {v}): {} against the card's {card_dir}",
            ray.dir()
        );
    }
    // The field of view: 512 pixels of 0.002 at distance 1.
    assert!((field_of_view() - 2.0 * 0.512f32.atan().to_degrees()).abs() < 1e-4);
}

#[test]
fn bytes_wrap_as_the_cards_and_srgb_round_trips_every_byte() {
    // (int) then %c keeps the low 8 bits.
    for (c, want) in [
        (13.0, 13),
        (255.9, 255),
        (256.0, 0),
        (300.0, 44),
        (600.5, 88),
    ] {
        assert_eq!(wrap_to_byte(c), want, "the card prints {c} as byte {want}");
    }
    // --faithful hands the writer the linear value of each byte: it must come back exact.
    for byte in 0..=255u8 {
        let back = encode_channel(srgb_to_linear(f32::from(byte) / 255.0));
        assert_eq!(
            back, byte,
            "byte {byte} must survive sRGB decoding and encoding"
        );
    }
    // The default maps a sample as the card maps a pixel: black (0) is 13 of 255.
    let black = display_to_linear(Vec3::ZERO);
    assert_eq!(encode_channel(black.x), 13, "the card's floor of 13");
}

const EXE: &str = env!("CARGO_BIN_EXE_ch11_card");

/// A number field of the `--json` summary.
fn json_number(json: &str, key: &str) -> f64 {
    let at = json
        .find(&format!("\"{key}\":"))
        .unwrap_or_else(|| panic!("{key} in {json}"));
    let rest = &json[at + key.len() + 3..];
    let end = rest.find([',', '}']).unwrap_or(rest.len());
    rest[..end]
        .parse()
        .unwrap_or_else(|_| panic!("{key} = {}", &rest[..end]))
}

#[test]
fn the_cards_rays_by_kind_are_the_cards() {
    // One primary ray per sample, exactly. The card's own counts at 512×512 and 64 samples
    // (counting its calls: 16 777 216 primary, 13 086 925 shadow, 6 463 402 mirror rays) are
    // 0.780 shadow and 0.385 mirror rays per primary ray, and its deepest path is 14
    // bounces. The fractions are the scene's (how much of the view is floor, sphere, sky)
    // and hardly change with the image's size: at 64×64 and 4 samples they come to 0.784
    // and 0.388 (0.779 and 0.382 with --faithful), so 0.02 is five times that drift. A
    // mirror ray trapped inside an overlapping sphere would reach the depth limit (1000)
    // and, with --faithful, make 0.89 mirror rays per primary ray.
    let small = ["--width", "64", "--height", "64", "--spp", "4", "--json"];
    for faithful in [false, true] {
        let args = if faithful {
            [&small[..], &["--faithful"]].concat()
        } else {
            small.to_vec()
        };
        let (_, _, json) = common::render_chapter(EXE, "ch11_rays", &args);
        let primary = json_number(&json, "primary");
        let shadow = json_number(&json, "shadow") / primary;
        let mirror = json_number(&json, "reflection") / primary;
        let depth = json_number(&json, "max_depth_reached");
        assert_eq!(primary, 64.0 * 64.0 * 4.0, "one primary ray per sample");
        assert!(
            (shadow - 0.780).abs() < 0.02 && (mirror - 0.385).abs() < 0.02 && depth <= 16.0,
            "faithful {faithful}: {shadow:.3} shadow and {mirror:.3} mirror rays per primary \
             ray, deepest {depth}; the card's are 0.78, 0.385 and 14 (are spheres hit from \
             inside? see card_hit)"
        );
    }
}

#[test]
fn bad_card_arguments_get_one_line_exit_2_and_no_file() {
    use common::{assert_refused, scratch_dir};
    let dir = scratch_dir("ch11_bad");
    let out = dir.join("x.png");
    let cases: [(&[&str], &str); 8] = [
        (
            &["--faithful", "--sampler", "r2"],
            "give it without --sampler",
        ),
        (&["--faithful", "--seed", "2"], "give it without --seed"),
        (
            &["--faithful", "--aperture", "0.1"],
            "give it without --aperture",
        ),
        (
            &["--faithful", "--offset", "none"],
            "give it without --offset",
        ),
        (&["--faithful=yes"], "takes no value"),
        (&["--faithful", "--faithful"], "given twice"),
        (&["--light-samples", "4"], "is not used by ch11_card"),
        (&["--fresnel", "schlick"], "is not used by ch11_card"),
    ];
    for (args, says) in cases {
        assert_refused(EXE, &out, args, says);
    }
}
