//! Where a run's pictures go by default: names that carry the scene and every setting the
//! command line changed, and the diagram and heat maps beside the image.

use std::path::{Path, PathBuf};

use super::{ChapterCli, Options};
use crate::own::Own;
use crate::tracer::TraceSettings;

/// What a run's default file names carry after the chapter's name: the scene, when it is
/// not the first, and every setting the command line changed (`-underwater`,
/// `-offset-none`, `-depth-10`, `-spp-4`), so that no run with other settings silently
/// overwrites another's pictures.
pub(super) fn name_suffix<O: Own>(o: &Options, chapter: &ChapterCli, own: &O) -> String {
    let mut parts: Vec<String> = Vec::new();
    if let Some(scene) = o
        .scene
        .as_deref()
        .filter(|s| Some(s) != chapter.scenes.first())
    {
        parts.push(scene.to_string());
    }
    // The settings as the chapter's own options alone leave them (chapter 12's model has
    // its own offset), against what the command line made of them.
    settings_parts(&o.settings, &own.baseline(*chapter.settings), &mut parts);
    parts.extend(own.name_parts());
    if o.spp != chapter.frame.spp {
        parts.push(format!("spp-{}", o.spp));
    }
    parts.iter().map(|p| format!("-{p}")).collect()
}

/// A part for each setting in which `now` differs from `was`.
fn settings_parts(now: &TraceSettings, was: &TraceSettings, parts: &mut Vec<String>) {
    if now.offset != was.offset {
        parts.push(format!("offset-{}", now.offset.name()));
    }
    if now.max_depth != was.max_depth {
        parts.push(format!("depth-{}", now.max_depth));
    }
    if now.fresnel != was.fresnel {
        parts.push(now.fresnel.name().to_string());
    }
    if now.min_weight != was.min_weight {
        parts.push(format!("min-weight-{}", now.min_weight));
    }
    if now.material_stop != was.material_stop {
        parts.push("material-stop-off".to_string());
    }
    if now.bvh != was.bvh {
        parts.push(format!("bvh-{}", now.bvh.map_or("none", |k| k.name())));
    }
    let (a, b) = (now.sampling, was.sampling);
    if a.sampler != b.sampler {
        parts.push(a.sampler.name().to_string());
    }
    if a.seed != b.seed {
        parts.push(format!("seed-{}", a.seed));
    }
    if a.filter != b.filter {
        parts.push(a.filter.name().to_string());
    }
    if now.light_samples != was.light_samples {
        parts.push(format!("light-samples-{}", now.light_samples));
    }
    if a.lens.aperture != b.lens.aperture {
        parts.push(format!("aperture-{}", a.lens.aperture));
    }
    if a.lens.focus_distance != b.lens.focus_distance {
        parts.push(format!("focus-{}", a.lens.focus_distance));
    }
}

/// `dir/name-SUFFIX.png` for `dir/name.png`: where a chapter's other pictures go.
pub fn beside(image: &Path, suffix: &str) -> PathBuf {
    let stem = image
        .file_stem()
        .map_or("image".into(), |s| s.to_string_lossy());
    image.with_file_name(format!("{stem}-{suffix}.png"))
}
