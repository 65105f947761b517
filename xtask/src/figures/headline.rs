//! The first page's figure (issue 40): held-out goal reach at d = 0–10 of the learners
//! that carry the thesis' question, under the reading the write-up answers with (top)
//! and the literal one (below), each with its own ceiling, oracle and floor and the
//! thesis' 90 %. Drawn from the `headline` tables alone.

use anyhow::Result;

use super::build::{Drawn, Job, THESIS_90};
use super::charts::{ByDelay, Stacked};
use super::*;

/// One reading's rows of a `headline` table.
fn rows_of(df: &DataFrame, reading: &str) -> Result<DataFrame> {
    let mask = df.column("reading")?.str()?.equal(reading);
    Ok(df.filter(&mask)?)
}

/// (delay, value) of one column of `headline_bounds` for one reading.
fn line(df: &DataFrame, column: &str) -> Result<Line> {
    Ok(ints(df, "delay")?
        .iter()
        .zip(floats(df, column)?)
        .filter_map(|(d, v)| v.map(|v| (d.unwrap_or(0) as f64, v)))
        .collect())
}

pub(super) fn headline(job: &Job) -> Result<Drawn> {
    /// Two panels stacked, as the readings' figures: 1000 wide, 560 per panel and a title.
    const STACKED: (u32, u32) = (1000, 1160);
    let means = read_table(job.table_dir, "headline")?;
    let limits = read_table(job.table_dir, "headline_bounds")?;
    let panel = |reading: &str, label: &str| -> Result<ByDelay> {
        let df = rows_of(&means, reading)?;
        let mut f = by_delay(
            &df,
            "held_out_mean_pct",
            Bars::Interval("ci95_low", "ci95_high"),
            format!(
                "{label} · held-out mean over seeds, 95 % interval · {}",
                seeds_label(&df)?
            ),
            "held-out goal reach [%]",
        )?;
        let b = rows_of(&limits, reading)?;
        f.bound = line(&b, "reachable_pct")?;
        f.oracle = line(&b, "oracle_beam_pct")?;
        f.floor = line(&b, "floor_held_out_pct")?;
        f.thesis = Some((90.0, THESIS_90));
        Ok(f)
    };
    use crate::headline::{ANSWER, LITERAL_READING, READING};
    let fig = Stacked {
        title: format!(
            "Can an echo state memory make fitted Q iteration work behind a delay? · profile {}",
            job.profile
        ),
        rows: vec![
            panel(ANSWER, &READING.replace('-', " "))?,
            panel(LITERAL_READING, "literal reading")?,
        ],
    };
    let files = render_sized(&fig, job.stem, STACKED)?;
    Ok((files, vec!["headline", "headline_bounds"]))
}
