//! The forest plot of the readings studies (sensitivity, the literal-path audit):
//! each factor's effect with its interval, one panel per learner, or with several
//! delays one panel per learner and delay, each with an x scale of its own: an effect
//! of 60 points without a delay would otherwise squeeze the 1–5-point effects behind a
//! delay onto a few pixels. Split from `charts.rs`.

use super::*;

/// Effects with intervals, one panel per learner and a line per factor over delay,
/// around a zero line (the sensitivity study).
pub(super) struct Effects {
    pub(super) title: String,
    /// learner → factor → (delay, mean effect, interval)
    pub(super) panels: Vec<(String, BTreeMap<String, Vec<BarPoint>>)>,
    /// The x axis: none, symmetric about 0 and just beyond the intervals (effects);
    /// or a fixed range (levels, such as held-out means in [0, 100] %).
    pub(super) range: Option<(f64, f64)>,
    pub(super) x_desc: &'static str,
    /// Pixels for the row labels (the factor names) left of each panel.
    pub(super) label_width: u32,
}

impl Figure for Effects {
    /// A forest plot per learner: one row per factor, the effect (factor − literal)
    /// along x with its interval, one marker per delay coloured by the delay, and one
    /// key for every panel below them, outside the data.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        if self.range.is_none() && self.delays().len() > 1 {
            return self.draw_per_delay(root);
        }
        let root = root.titled(&self.title, ("sans-serif", 16))?;
        let (plots, key) = root.split_vertically(root.dim_in_pixel().1 * 92 / 100);
        let n = self.panels.len().max(1);
        let grid = if n <= 2 { (1, n) } else { (2, n.div_ceil(2)) };
        let areas = plots.split_evenly(grid);
        // One x range for all panels, symmetric about 0 and just beyond the intervals.
        let reach = self
            .panels
            .iter()
            .flat_map(|p| p.1.values().flatten())
            .map(|&(_, m, e)| e.map_or(m.abs(), |(lo, hi)| lo.abs().max(hi.abs())))
            .filter(|v| v.is_finite())
            .fold(5.0f64, f64::max);
        let x = ((reach * 1.1 / 5.0).ceil() * 5.0).min(100.0);
        let (x_lo, x_hi) = self.range.unwrap_or((-x, x));
        let factors = self.factors();
        let delays = self.delays();
        let rows = factors.len().max(1) as f64;
        for (area, (learner, series)) in areas.iter().zip(&self.panels) {
            let names = factors.clone();
            let mut chart = ChartBuilder::on(area)
                .caption(learner, ("sans-serif", 16))
                .margin(8)
                .x_label_area_size(32)
                .y_label_area_size(self.label_width)
                .build_cartesian_2d(x_lo..x_hi, -0.5f64..rows - 0.5)?;
            chart
                .configure_mesh()
                .x_desc(self.x_desc)
                .y_labels(factors.len().max(1))
                .y_label_formatter(&move |y: &f64| {
                    let i = y.round();
                    if (y - i).abs() < 1e-6 && i >= 0.0 {
                        names.get(i as usize).cloned().unwrap_or_default()
                    } else {
                        String::new()
                    }
                })
                .x_label_formatter(&|v| format!("{v:.0}"))
                .light_line_style(WHITE.mix(0.0))
                .label_style(("sans-serif", 12))
                .axis_desc_style(("sans-serif", 13))
                .draw()?;
            chart.draw_series(std::iter::once(PathElement::new(
                vec![(0.0, -0.5), (0.0, rows - 0.5)],
                BLACK.stroke_width(1),
            )))?;
            for (row, factor) in factors.iter().enumerate() {
                let Some(points) = series.get(factor) else { continue };
                for &(d, m, e) in points {
                    let j = delays.iter().position(|v| *v == d).unwrap_or(0);
                    let c = colour(j);
                    // The delays of one factor stacked within its row.
                    let y = row as f64 + (j as f64 - (delays.len() as f64 - 1.0) / 2.0) * 0.14;
                    if let Some((lo, hi)) = e {
                        chart.draw_series(std::iter::once(PathElement::new(
                            vec![(lo.max(x_lo), y), (hi.min(x_hi), y)],
                            c.stroke_width(2),
                        )))?;
                    }
                    if m.is_finite() {
                        chart.draw_series(std::iter::once(Circle::new((m.clamp(x_lo, x_hi), y), 3, c.filled())))?;
                    }
                }
            }
        }
        for (j, d) in delays.iter().enumerate() {
            let (px, py) = (60 + j as i32 * 120, 16);
            let c = colour(j);
            key.draw(&PathElement::new(vec![(px, py), (px + 26, py)], c.stroke_width(2)))?;
            key.draw(&Circle::new((px + 13, py), 3, c.filled()))?;
            key.draw(&Text::new(format!("d = {d:.0}"), (px + 32, py - 7), ("sans-serif", 14)))?;
        }
        Ok(())
    }
}

impl Effects {
    /// Every factor of every panel, sorted: the rows of each panel.
    fn factors(&self) -> Vec<String> {
        let mut f: Vec<String> = self.panels.iter().flat_map(|p| p.1.keys().cloned()).collect();
        f.sort();
        f.dedup();
        f
    }

    /// Every delay of every panel, ascending.
    fn delays(&self) -> Vec<f64> {
        let mut d: Vec<f64> = self
            .panels
            .iter()
            .flat_map(|p| p.1.values().flatten().map(|q| q.0))
            .collect();
        d.sort_by(f64::total_cmp);
        d.dedup();
        d
    }

    /// The pixel size that gives each (learner, delay) panel room for its factor rows.
    pub(super) fn size(&self) -> (u32, u32) {
        let (rows, cols) = (self.panels.len().max(1) as u32, self.delays().len().max(1) as u32);
        if self.range.is_some() || cols == 1 {
            return SIZE;
        }
        (self.label_width + 230 * cols, 70 + 300 * rows)
    }

    /// A grid: a row per learner, a column per delay, each panel's x axis symmetric
    /// about 0 and just beyond its own intervals; factor names in the first column.
    fn draw_per_delay<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let root = root.titled(&self.title, caption_font(root, &self.title))?;
        let delays = self.delays();
        let factors = self.factors();
        let rows = factors.len().max(1) as f64;
        let (w, _) = root.dim_in_pixel();
        let (labels, grid) = root.split_horizontally(self.label_width.min(w / 3));
        let areas = grid.split_evenly((self.panels.len().max(1), delays.len()));
        let cells = labels.split_evenly((self.panels.len().max(1), 1));
        for (r, (learner, series)) in self.panels.iter().enumerate() {
            // The learner's name and its factor names, left of its row of panels.
            let label_area = &cells[r];
            let (_, lh) = label_area.dim_in_pixel();
            label_area.draw(&Text::new(learner.clone(), (4, 4), ("sans-serif", 15)))?;
            let (top, bottom) = (PANEL_TOP as f64, 32.0);
            for (i, f) in factors.iter().enumerate() {
                let y = top + (lh as f64 - top - bottom) * (rows - 1.0 - i as f64 + 0.5) / rows;
                label_area.draw(&Text::new(f.clone(), (6, y as i32 - 6), ("sans-serif", 12)))?;
            }
            for (j, d) in delays.iter().enumerate() {
                let area = &areas[r * delays.len() + j];
                // (factor's row, mean effect, interval) of this learner at this delay.
                let points: Vec<(usize, f64, Interval)> = factors
                    .iter()
                    .enumerate()
                    .filter_map(|(i, f)| series.get(f)?.iter().find(|p| p.0 == *d).map(|&(_, m, e)| (i, m, e)))
                    .collect();
                let reach = points
                    .iter()
                    .map(|&(_, m, e)| e.map_or(m.abs(), |(lo, hi)| lo.abs().max(hi.abs())))
                    .filter(|v| v.is_finite())
                    .fold(1.0f64, f64::max);
                let x = nice_reach(reach * 1.1);
                let mut builder = ChartBuilder::on(area);
                // The delay names the top row's panels; lower rows get the same room.
                if r == 0 {
                    builder.caption(format!("d = {d:.0}"), ("sans-serif", 14)).margin_top(4);
                } else {
                    builder.margin_top(PANEL_TOP);
                }
                let mut chart = builder
                    .margin_left(12)
                    .margin_right(16)
                    .x_label_area_size(32)
                    .y_label_area_size(0)
                    .build_cartesian_2d(-x..x, -0.5f64..rows - 0.5)?;
                let last = r + 1 == self.panels.len();
                chart
                    .configure_mesh()
                    .x_desc(if last { self.x_desc } else { "" })
                    .x_labels(5)
                    .y_labels(factors.len().max(1))
                    .x_label_formatter(&|v| {
                        if v.fract().abs() < 1e-9 {
                            format!("{v:.0}")
                        } else {
                            format!("{v:.1}")
                        }
                    })
                    .light_line_style(WHITE.mix(0.0))
                    .label_style(("sans-serif", 11))
                    .axis_desc_style(("sans-serif", 11))
                    .draw()?;
                chart.draw_series(std::iter::once(PathElement::new(
                    vec![(0.0, -0.5), (0.0, rows - 0.5)],
                    BLACK.stroke_width(1),
                )))?;
                let c = colour(j);
                for (i, m, e) in points {
                    // Factor 0 at the bottom, as the names left of the row.
                    let y = i as f64;
                    if let Some((lo, hi)) = e {
                        chart.draw_series(std::iter::once(PathElement::new(
                            vec![(lo.max(-x), y), (hi.min(x), y)],
                            c.stroke_width(2),
                        )))?;
                    }
                    if m.is_finite() {
                        chart.draw_series(std::iter::once(Circle::new((m.clamp(-x, x), y), 3, c.filled())))?;
                    }
                }
            }
        }
        Ok(())
    }
}

/// A 95 % interval, where the table has one.
type Interval = Option<(f64, f64)>;

/// Pixels above a panel's plotting area: the top row's caption and margin, the
/// others' margin; the factor names left of a row are placed with it.
const PANEL_TOP: u32 = 24;

/// The smallest of 1, 2, 5 × 10^k at or above `v`: an axis end a reader can read.
fn nice_reach(v: f64) -> f64 {
    let v = v.max(0.5);
    let e = 10f64.powf(v.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * e)
        .find(|x| *x >= v)
        .unwrap_or(10.0 * e)
        .min(100.0)
}

#[cfg(test)]
mod tests {
    use super::nice_reach;

    #[test]
    fn axis_ends_are_one_two_or_five_times_a_power_of_ten() {
        assert_eq!(nice_reach(0.3), 0.5);
        assert_eq!(nice_reach(1.7), 2.0);
        assert_eq!(nice_reach(4.0), 5.0);
        assert_eq!(nice_reach(63.0), 100.0);
        assert_eq!(nice_reach(12.0), 20.0);
    }
}
