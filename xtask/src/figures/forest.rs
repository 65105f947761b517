//! The forest plot of the readings studies (sensitivity, the literal-path audit):
//! each factor's effect with its interval, one panel per learner. Split from
//! `charts.rs`.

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
        let factors: Vec<String> = {
            let mut f: Vec<String> = self.panels.iter().flat_map(|p| p.1.keys().cloned()).collect();
            f.sort();
            f.dedup();
            f
        };
        let delays: Vec<f64> = {
            let mut d: Vec<f64> = self
                .panels
                .iter()
                .flat_map(|p| p.1.values().flatten().map(|q| q.0))
                .collect();
            d.sort_by(f64::total_cmp);
            d.dedup();
            d
        };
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
