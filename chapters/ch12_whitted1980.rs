//! Chapter 12 — Whitted 1980: the paper's illumination model, term by term, beside the
//! workbook's.
//!
//! Read `docs/ch12_whitted1980.md` and `src/whitted1980.rs`. The image is a glass sphere in
//! front of a mirror sphere over a red and yellow checkerboard, shaded with the paper's
//! `I = I_a + k_d Σ (N·L_j) + k_s Σ (N·L'_j)^n + k_s S + k_t T`; `--model workbook` shades
//! it with chapter 6's `trace()` (Fresnel, error-bound offsets) instead.
//!
//!     cargo run --bin ch12_whitted1980
//!     cargo run --bin ch12_whitted1980 -- --model workbook

use std::process::ExitCode;
use std::sync::LazyLock;

use whitted::Vec3;
use whitted::app::Chapter;
use whitted::app::SceneFn::Fixed;
use whitted::cli::{Frame, Opt};
use whitted::diagram::{self, Diagram, Drawing, Figure};
use whitted::own::adaptive::{self, AdaptiveArgs, WithAdaptive};
use whitted::own::{Own, OwnFlag, Run};
use whitted::ray::Ray;
use whitted::raylog::Shade;
use whitted::render::PixelRule;
use whitted::scenes::whitted1980::whitted1980;
use whitted::tracer::{TraceSettings, Tracer};
use whitted::whitted1980::{self, Model, trace_paper};

/// The chapter, as its binary runs it and the tests read it.
pub fn chapter() -> Chapter<Whitted1980> {
    Chapter {
        name: "ch12_whitted1980",
        number: 12,
        title: "Whitted 1980: the paper's illumination model beside the workbook's",
        scenes: &[("whitted1980", Fixed(whitted1980))],
        // The paper's fixed t_min, depth 6, no tree.
        settings: whitted1980::settings(),
        // Pixel (258, 240) at 640×480: the mirror sphere, where it reflects the glass
        // sphere, which sends S back to the mirror and T through itself.
        probe: (0.404, 0.5),
        // The paper's model has no Fresnel split (and point lights through a pinhole: it
        // takes none of chapter 10's sampling knobs).
        leaves_out: &[Opt::Fresnel, Opt::MaterialStop],
        frame: Frame::VGA,
        diagram: diagram::WHITTED1980,
        // trace(): the paper's model, or with --model workbook chapter 6's; and Whitted's
        // adaptive supersampling (--adaptive, --max-level).
        own: Whitted1980::PAPER,
    }
}

fn main() -> ExitCode {
    chapter().run()
}

/// What chapter 12 brings of its own: `--model`, which picks the `trace()` (and where
/// spawned rays start unless `--offset` says), and Whitted's adaptive supersampling.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Whitted1980 {
    pub model: Model,
    pub adaptive: AdaptiveArgs,
}

impl Whitted1980 {
    /// The paper's model, no adaptive sampling: the chapter's default.
    pub const PAPER: Whitted1980 = Whitted1980 {
        model: Model::Paper,
        adaptive: AdaptiveArgs::OFF,
    };
}

impl WithAdaptive for Whitted1980 {
    fn adaptive(&mut self) -> &mut AdaptiveArgs {
        &mut self.adaptive
    }
}

static FLAGS: LazyLock<[OwnFlag<Whitted1980>; 3]> = LazyLock::new(|| {
    let [threshold, level] = adaptive::flags();
    [
        threshold,
        level,
        OwnFlag {
            flag: "--model",
            value: "M",
            help: "the illumination model: paper (Whitted 1980; --offset fixed), workbook (Fresnel; --offset bound)",
            default: |o| o.model.name().to_string(),
            set: |o, value| {
                let models = [("paper", Model::Paper), ("workbook", Model::Workbook)];
                o.model = whitted::cli::choice("--model", value, &models)?;
                Ok(())
            },
        },
    ]
});

impl Own for Whitted1980 {
    fn trace(&self, tracer: &mut Tracer, ray: &Ray) -> Vec3 {
        match self.model {
            Model::Paper => trace_paper(tracer, ray),
            Model::Workbook => tracer.trace_primary(ray),
        }
    }

    fn shade(&self) -> Shade {
        match self.model {
            Model::Paper => whitted1980::paper_terms,
            Model::Workbook => whitted::shading::phong_terms,
        }
    }

    fn flags() -> &'static [OwnFlag<Self>] {
        &*FLAGS
    }

    /// Each model starts its spawned rays its own way unless `--offset` says.
    fn finish(&mut self, run: Run, given: &dyn Fn(&str) -> bool) -> Result<(), String> {
        if !given("--offset") {
            run.settings.offset = self.model.offset();
        }
        self.adaptive.finish(&run)
    }

    fn json(&self) -> String {
        let paper = if self.model == Model::Paper {
            ",\"model\":\"paper\""
        } else {
            ""
        };
        paper.to_string()
    }

    fn baseline(&self, settings: TraceSettings) -> TraceSettings {
        TraceSettings {
            offset: self.model.offset(),
            ..settings
        }
    }

    fn name_parts(&self) -> Vec<String> {
        let model = (self.model != Whitted1980::PAPER.model).then(|| self.model.name().to_string());
        model.into_iter().chain(self.adaptive.name_part()).collect()
    }

    fn pixels(&self) -> Option<&dyn PixelRule> {
        self.adaptive.pixels()
    }

    fn draw(&self, d: &Drawing, _: &Diagram) -> Figure {
        diagram::paper_tree(d, self.model == Model::Paper)
    }
}
