//! The `probes` figure (issue 19): per decoded quantity (the state, the forces in
//! flight, past states) a panel of R² against the delay, one line per memory.

use anyhow::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::canvas::{Figure, colour};
use super::looks::{Look, Mark, look};

/// (memory, (delay, mean R², std)) series of one panel.
pub(super) type ProbeSeries = (String, Vec<(f64, f64, f64)>);

pub(super) struct Probes {
    pub(super) title: String,
    /// (panel title, series), one panel per decoded quantity.
    pub(super) panels: Vec<(String, Vec<ProbeSeries>)>,
    /// Lines under the key: what a panel left out showed (see [`drop_flat_panels`]).
    pub(super) notes: Vec<String>,
}

/// A panel whose every value is at least this says only "every memory holds it":
/// it is left out and said in a note, where its lines would hide one another.
pub(super) const ALL_HELD: f64 = 0.98;

/// Leave out the panels where every memory's R² is at least [`ALL_HELD`] at every
/// delay; one note per panel left out, with its least value.
pub(super) fn drop_flat_panels(
    panels: Vec<(String, Vec<ProbeSeries>)>,
) -> (Vec<(String, Vec<ProbeSeries>)>, Vec<String>) {
    let mut notes = Vec::new();
    let kept = panels
        .into_iter()
        .filter(|(title, series)| {
            let least = series
                .iter()
                .flat_map(|s| s.1.iter().map(|p| p.1))
                .fold(f64::INFINITY, f64::min);
            let flat = !series.is_empty() && least >= ALL_HELD;
            if flat {
                notes.push(format!(
                    "{title}: every memory's decoders reach R² ≥ {least:.3} at every delay (panel left out)"
                ));
            }
            !flat
        })
        .collect();
    (kept, notes)
}

/// The look of a memory: that of the learner built on it, so that the probes and the
/// learning figures draw each memory alike.
fn memory_look(memory: &str) -> Look {
    look(match memory {
        "reservoir" => "esfq",
        "reservoir-searched" => "esfq-searched",
        "reservoir-action-feedback" => "esfq-action-feedback",
        "reservoir-extended" => "esfq-extended",
        "reservoir-extended-action-feedback" => "esfq-extended-action-feedback",
        "delay-line" => "nfq-delay-line",
        "augmented-state" => "nfq-augmented",
        other => other,
    })
}

/// R² below this is drawn at it: a decoder worse than the mean is "nothing".
const FLOOR: f64 = -0.1;

impl Figure for Probes {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let root = root.titled(&self.title, ("sans-serif", 20))?;
        let (plots, key) = root.split_vertically(root.dim_in_pixel().1 * 78 / 100);
        let areas = plots.split_evenly((1, self.panels.len().max(1)));
        let d_max = self
            .panels
            .iter()
            .flat_map(|p| p.1.iter().flat_map(|s| s.1.iter().map(|q| q.0)))
            .fold(1.0, f64::max);
        for (area, (title, series)) in areas.iter().zip(&self.panels) {
            let mut chart = ChartBuilder::on(area)
                .caption(title, ("sans-serif", 16))
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(48)
                .build_cartesian_2d(0f64..d_max + 1.0, FLOOR..1.05f64)?;
            chart
                .configure_mesh()
                .x_desc("action delay d [cycles]")
                .y_desc("cross-validated R²")
                // One label per whole cycle (the default would repeat rounded ones).
                .x_labels((d_max as usize + 2).min(16))
                .x_label_formatter(&|x| format!("{x:.0}"))
                .y_label_formatter(&|y| format!("{y:.1}"))
                .light_line_style(WHITE.mix(0.0))
                .label_style(("sans-serif", 13))
                .axis_desc_style(("sans-serif", 14))
                .draw()?;
            for (i, (name, pts)) in series.iter().enumerate() {
                let (c, l) = (colour(i), memory_look(name));
                let at = |y: f64| y.max(FLOOR);
                let line = pts.iter().map(|p| (p.0, at(p.1)));
                if l.dashed {
                    chart.draw_series(DashedLineSeries::new(line, 8, 5, c.stroke_width(2)))?;
                } else {
                    chart.draw_series(LineSeries::new(line, c.stroke_width(2)))?;
                }
                chart.draw_series(pts.iter().map(|p| Mark {
                    at: (p.0, at(p.1)),
                    look: l,
                    colour: c,
                    line: false,
                }))?;
                chart.draw_series(pts.iter().filter(|p| p.2.is_finite()).map(|p| {
                    PathElement::new(
                        vec![(p.0, at(p.1 - p.2)), (p.0, at(p.1 + p.2).min(1.05))],
                        c.stroke_width(1),
                    )
                }))?;
            }
        }
        // One key for every panel, below them (the memories are the same in each).
        let names: Vec<&str> = self
            .panels
            .first()
            .map_or(Vec::new(), |p| p.1.iter().map(|s| s.0.as_str()).collect());
        let cols = 3usize;
        for (i, name) in names.iter().enumerate() {
            let (x, y) = (40 + (i % cols) as i32 * 300, 20 + (i / cols) as i32 * 24);
            key.draw(&Mark {
                at: (x + 14, y),
                look: memory_look(name),
                colour: colour(i),
                line: true,
            })?;
            key.draw(&Text::new(name.to_string(), (x + 38, y - 8), ("sans-serif", 15)))?;
        }
        let below = 20 + names.len().div_ceil(cols) as i32 * 24;
        let notes = std::iter::once(format!(
            "R² below {FLOOR} (worse than predicting the mean) is drawn at {FLOOR}; bars: ± std over seeds"
        ))
        .chain(self.notes.iter().cloned());
        for (j, note) in notes.enumerate() {
            key.draw(&Text::new(note, (40, below + j as i32 * 18), ("sans-serif", 13)))?;
        }
        Ok(())
    }
}
