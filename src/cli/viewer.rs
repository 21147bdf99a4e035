//! `--html FILE`: the plan in a self-contained 3D viewer page. The scene comes from
//! [`fold_plan::fold::scene`]; the page is `assets/viewer.html` with the scene as JSON and
//! the viewer bundle (viewer/src/viewer.js and three.js, built by `npm run build` in
//! viewer/) inlined, so it opens without network access. Written atomically.

use std::path::Path;

use fold_plan::fold::scene::{scene, sequence_scene, Scene};
use fold_plan::fold::sequence::SequencePlan;
use fold_plan::fold::Plan;
use fold_plan::task::FoldTask;

use super::files::write_output;
use super::CliError;

const TEMPLATE: &str = include_str!("../../assets/viewer.html");
pub(crate) const BUNDLE: &str = include_str!("../../assets/viewer.bundle.js");
pub(crate) const THREE_LICENSE: &str = include_str!("../../assets/LICENSE-three.js.txt");

/// Text as HTML character data.
pub(crate) fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Fills the template's `{{NAME}}` slots in one pass, so that no filled-in text is read
/// again as a slot.
pub(crate) fn fill(template: &str, slots: &[(&str, &str)]) -> String {
    let mut out =
        String::with_capacity(template.len() + slots.iter().map(|s| s.1.len()).sum::<usize>());
    let mut rest = template;
    while let Some(at) = rest.find("{{") {
        out.push_str(&rest[..at]);
        let tail = &rest[at..];
        match slots.iter().find(|(name, _)| {
            tail[2..].starts_with(name) && tail[2 + name.len()..].starts_with("}}")
        }) {
            Some((name, value)) => {
                out.push_str(value);
                rest = &tail[4 + name.len()..];
            }
            None => {
                out.push_str("{{");
                rest = &tail[2..];
            }
        }
    }
    out.push_str(rest);
    out
}

/// `value` as JSON for a script element: "</" would end the element early; "<\/" is the
/// same JSON string.
pub(crate) fn script_json(value: &impl serde::Serialize) -> String {
    serde_json::to_string(value)
        .expect("the scene serialises")
        .replace("</", "<\\/")
}

/// The viewer page of `plan`.
pub fn page(task: &FoldTask, plan: &Plan, title: &str, summary: &str) -> Result<String, CliError> {
    let scene = scene(task, plan, title.to_string(), summary.to_string())
        .map_err(|e| CliError::Io(format!("--html: the plan does not fit the robot: {e}")))?;
    Ok(scene_page(&scene, title))
}

/// The page of a scene.
fn scene_page(scene: &Scene, title: &str) -> String {
    let json = script_json(scene);
    fill(
        TEMPLATE,
        &[
            ("TITLE", &escape(title)),
            ("SCENE", &json),
            ("BUNDLE", BUNDLE),
            ("LICENSE", THREE_LICENSE),
        ],
    )
}

/// Writes the viewer page of a fold sequence's joined plan to `file`: each state's garment
/// is its fold's strip in its fold's frame.
pub fn write_sequence(p: &SequencePlan, summary: &str, file: &Path) -> Result<(), CliError> {
    let first = &p.folds[0].task;
    let title = format!(
        "fold-plan: the fold sequence '{}' ({} folds) on {}",
        first.spec().name.trim_end_matches(" (fold 1)"),
        p.folds.len(),
        first.robot().name()
    );
    let folds: Vec<(&FoldTask, std::ops::Range<usize>)> = p
        .folds
        .iter()
        .map(|f| (f.task.as_ref(), f.states.clone()))
        .collect();
    let scene = sequence_scene(&folds, &p.plan, title.clone(), summary.to_string())
        .map_err(|e| CliError::Io(format!("--html: the plan does not fit the robot: {e}")))?;
    write_output("--html", file, scene_page(&scene, &title).as_bytes())
}

/// Writes the viewer page of `plan` to `file`.
pub fn write(task: &FoldTask, plan: &Plan, summary: &str, file: &Path) -> Result<(), CliError> {
    let spec = task.spec();
    let title = format!(
        "fold-plan: '{}' on {} at x_f = {} m ({} path)",
        spec.name,
        task.robot().name(),
        spec.fold.x_f,
        spec.fold.path
    );
    write_output(
        "--html",
        file,
        page(task, plan, &title, summary)?.as_bytes(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slots_are_filled_once() {
        let t = "a {{X}} b {{Y}} c {{Z}} {{";
        let s = fill(t, &[("X", "{{Y}}"), ("Y", "<y>")]);
        assert_eq!(s, "a {{Y}} b <y> c {{Z}} {{");
        assert_eq!(escape("<a & \"b\">"), "&lt;a &amp; &quot;b&quot;&gt;");
    }
}
