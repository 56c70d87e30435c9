//! The workbook's `e`: what the plot pane shows, as an SVG and a CSV for
//! the export folder, named after the lesson, step and plot
//! (`zeta-underdamped-2-response.svg`; the front end numbers a name taken).

use crate::export::{self, Report};
use crate::lesson::display_name;
use crate::ui::plot::{self, PlotInput, kinds};

use super::effect::Export;
use super::model::Model;

/// The plot pane's figure as the files to write, or why not (in words).
pub fn export(model: &Model) -> Result<Export, String> {
    let setting = model.setting();
    let input = PlotInput {
        params: setting.params(),
        values: setting.values(),
        options: model.view().time_plot,
        model: model.lesson().inputs.kind(),
        time: model.animation_time(),
        record: model.record_plot(),
    };
    let mut figure = kinds::figure(model.plot, &input, export::SAMPLES);
    let mut title = title(model);
    // The files follow the frame: an open exercise's answer reads `?`.
    if let Some(giveaway) = model.giveaway() {
        figure = figure.masked(&giveaway);
        title = title.map(|line| giveaway.mask(&line));
    }
    let Report { svg, csv } = Report::new(&figure, &title)?;
    Ok(Export {
        dir: model.export_dir.clone(),
        stem: stem(model),
        files: vec![("svg", svg), ("csv", csv)],
    })
}

/// `zeta-<lesson id>-<step from 1>-<plot>`.
fn stem(model: &Model) -> String {
    format!(
        "zeta-{}-{}-{}",
        model.lesson().id,
        model.step_index() + 1,
        model.plot.name()
    )
}

/// The lesson, step and plot; then the lesson's parameters with their
/// units, ζ and the regime.
fn title(model: &Model) -> [String; 2] {
    let lesson = model.lesson();
    let heading = format!(
        "{} · step {} of {}: {} · {}",
        lesson.title,
        model.step_index() + 1,
        lesson.steps.len(),
        model.step().title,
        plot::title(model.plot, lesson.inputs.kind())
    );
    let setting = model.setting();
    let named: Vec<(String, f64, &str)> = model
        .parameters()
        .iter()
        .filter_map(|spec| {
            let value = setting.value(&spec.name)?;
            Some((display_name(&spec.name), value, spec.unit.as_str()))
        })
        .collect();
    let named = named
        .iter()
        .map(|(name, value, unit)| (name.as_str(), *value, *unit));
    [heading, export::parameters_line(named, model.params())]
}
