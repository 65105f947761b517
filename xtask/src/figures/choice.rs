//! The memory chosen by probe (`probe-choice`, issue 39): each grid member's least R²
//! of decoding the forces in flight over the probed delays, against its size, with
//! the best member of each size joined, the rule's threshold and the chosen member.

use anyhow::Result;

use super::build::{Drawn, Job};
use super::*;

/// One dot per member, the best of each size, the threshold and the choice.
struct Choice {
    title: String,
    /// (size, least R²) of every member.
    members: Vec<(f64, f64)>,
    /// (size, the best least R² among that size's members).
    best: Vec<(f64, f64)>,
    threshold: f64,
    chosen: Option<(f64, f64)>,
    max_size: f64,
}

impl Figure for Choice {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        // Below 0 a decoder does worse than the mean: drawn at the axis.
        let clamp = |(x, y): (f64, f64)| (x, y.max(0.0));
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, caption_font(root, &self.title))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(64)
            .build_cartesian_2d((10f64..self.max_size * 1.5).log_scale(), 0f64..1.02f64)?;
        chart
            .configure_mesh()
            .x_desc("reservoir size N [units] (log scale)")
            .y_desc("least R² over the forces in flight and delays")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_label_formatter(&|y| format!("{y:.1}"))
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .draw()?;
        let grey = RGBColor(150, 150, 150);
        chart
            .draw_series(
                self.members
                    .iter()
                    .map(|&p| Circle::new(clamp(p), 3, grey.mix(0.6).filled())),
            )?
            .label("a grid member")
            .legend(move |(x, y)| Circle::new((x + 10, y), 3, grey.filled()));
        let c = colour(0);
        chart
            .draw_series(LineSeries::new(self.best.iter().map(|&p| clamp(p)), c.stroke_width(2)))?
            .label("the best member of each size")
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        let red = colour(1);
        chart
            .draw_series(LineSeries::new(
                [(10.0, self.threshold), (self.max_size * 1.5, self.threshold)],
                red.stroke_width(1),
            ))?
            .label(format!("the rule's threshold, R² = {}", self.threshold))
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], red.stroke_width(1)));
        if let Some(p) = self.chosen {
            chart
                .draw_series([Cross::new(clamp(p), 9, BLACK.stroke_width(3))])?
                .label("chosen: the smallest that qualifies")
                .legend(|(x, y)| Cross::new((x + 10, y), 6, BLACK.stroke_width(2)));
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .label_font(("sans-serif", 14))
            .draw()?;
        Ok(())
    }
}

/// `probe-choice`: the `probe_choice` table as one figure.
pub(super) fn probe_choice(job: &Job) -> Result<Drawn> {
    let df = read_table(job.table_dir, "probe_choice")?;
    let size: Vec<f64> = floats(&df, "size")?
        .into_iter()
        .map(|v| v.unwrap_or(f64::NAN))
        .collect();
    let least: Vec<f64> = floats(&df, "least_r2")?
        .into_iter()
        .map(|v| v.unwrap_or(f64::NAN))
        .collect();
    let chosen: Vec<bool> = df.column("chosen")?.bool()?.iter().map(|b| b == Some(true)).collect();
    let delays: Vec<String> = df
        .get_column_names()
        .iter()
        .filter_map(|n| n.strip_prefix("least_r2_d").map(str::to_string))
        .collect();
    let mut best: BTreeMap<i64, f64> = BTreeMap::new();
    for (s, r) in size.iter().zip(&least) {
        let e = best.entry(*s as i64).or_insert(f64::NEG_INFINITY);
        *e = e.max(*r);
    }
    let qualifying = df
        .column("qualifies")?
        .bool()?
        .iter()
        .filter(|b| *b == Some(true))
        .count();
    let f = Choice {
        title: job.title(
            "the forces in flight read from each reservoir, random forces",
            &format!(
                "d = {}; {} of {} members qualify",
                delays.join(", "),
                qualifying,
                size.len()
            ),
        ),
        members: size.iter().copied().zip(least.iter().copied()).collect(),
        best: best.iter().map(|(s, r)| (*s as f64, *r)).collect(),
        threshold: floats(&df, "min_r2")?.first().copied().flatten().unwrap_or(f64::NAN),
        chosen: (0..size.len()).find(|&i| chosen[i]).map(|i| (size[i], least[i])),
        max_size: size.iter().copied().fold(10.0, f64::max),
    };
    Ok((render(&f, job.stem)?, vec!["probe_choice"]))
}

/// `probe-chosen`: the learners on the chosen reservoir against augmented-state NFQ
/// and the default feedback reservoir under the working reading, held-out means with
/// intervals, from the `decoupling` table.
pub(super) fn probe_chosen(job: &Job) -> Result<Drawn> {
    let df = read_table(job.table_dir, "decoupling")?;
    let mut f = by_delay(
        &df,
        "held_out_mean_pct",
        Bars::Interval("ci95_low", "ci95_high"),
        job.title(
            "held-out goal reach of the best episodes' policies: the reservoir chosen by probe",
            &seeds_label(&df)?,
        ),
        "held-out goal reach [%], mean and 95 % interval",
    )?;
    // The references, once per delay (every learner's row carries them).
    let (delay, judge, feedback) = (
        ints(&df, "delay")?,
        floats(&df, "nfq_augmented_mean_pct")?,
        floats(&df, "default_feedback_mean_pct")?,
    );
    for (name, v) in [
        (format!("{} (working-reading)", crate::decoupling::JUDGE), &judge),
        (
            format!("{} (working-reading)", crate::decoupling::DEFAULT_FEEDBACK),
            &feedback,
        ),
    ] {
        let mut points: BTreeMap<i64, f64> = BTreeMap::new();
        for (d, x) in delay.iter().zip(v) {
            if let (Some(d), Some(x)) = (d, x)
                && x.is_finite()
            {
                points.insert(*d, *x);
            }
        }
        if !points.is_empty() {
            f.series
                .insert(name, points.into_iter().map(|(d, x)| (d as f64, x, None)).collect());
        }
    }
    Ok((render(&f, job.stem)?, vec!["decoupling"]))
}
