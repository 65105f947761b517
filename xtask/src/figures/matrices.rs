//! Reservoir weight matrices as heatmaps (fig 5.3).

use super::*;

/// Two weight-matrix heatmaps with a shared diverging colour scale (fig 5.3).
pub(super) struct Matrices {
    pub(super) title: String,
    /// panel → (size, row-major weights, spectral radius, zero fraction)
    pub(super) panels: Vec<(String, usize, Vec<f64>, f64, f64)>,
}

pub(super) fn diverging(v: f64, max: f64) -> RGBColor {
    let t = (v / max).clamp(-1.0, 1.0);
    let mix = |a: f64, b: f64, s: f64| (a + (b - a) * s).round() as u8;
    if t >= 0.0 {
        RGBColor(mix(255.0, 178.0, t), mix(255.0, 24.0, t), mix(255.0, 43.0, t))
    } else {
        RGBColor(mix(255.0, 33.0, -t), mix(255.0, 102.0, -t), mix(255.0, 172.0, -t))
    }
}

impl Figure for Matrices {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let root = root.titled(&self.title, ("sans-serif", 20))?;
        let (main, bar) = root.split_horizontally(SIZE.0 - 150);
        let max = self
            .panels
            .iter()
            .flat_map(|p| p.2.iter())
            .fold(0.0f64, |m, v| m.max(v.abs()))
            .max(1e-12);
        let areas = main.split_evenly((1, self.panels.len().max(1)));
        for (area, (name, n, w, rho, zeros)) in areas.iter().zip(&self.panels) {
            let n = *n;
            let mut chart = ChartBuilder::on(area)
                .caption(
                    format!("{name}: ρ = {rho:.2}, {:.0} % zeros", 100.0 * zeros),
                    ("sans-serif", 17),
                )
                .margin(12)
                .x_label_area_size(36)
                .y_label_area_size(40)
                .build_cartesian_2d(0..n as i32, 0..n as i32)?;
            // Row 0 at the top, as a matrix is read.
            let top = n as i32 - 1;
            chart
                .configure_mesh()
                .disable_mesh()
                .y_label_formatter(&move |y| {
                    if *y > top {
                        String::new()
                    } else {
                        (top - *y).to_string()
                    }
                })
                .x_desc("column j")
                .y_desc("row i")
                .label_style(("sans-serif", 13))
                .axis_desc_style(("sans-serif", 14))
                .draw()?;
            chart.draw_series((0..n).flat_map(|i| (0..n).map(move |j| (i, j))).map(|(i, j)| {
                let v = w[i * n + j];
                let y = top - i as i32;
                Rectangle::new([(j as i32, y), (j as i32 + 1, y + 1)], diverging(v, max).filled())
            }))?;
        }
        let mut cb = ChartBuilder::on(&bar)
            .margin_top(60)
            .margin_bottom(60)
            .margin_right(12)
            .y_label_area_size(90)
            .build_cartesian_2d(0f64..1f64, -max..max)?;
        cb.configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_label_formatter(&|v| format!("{:.2}", if v.abs() < 5e-3 { 0.0 } else { *v }))
            .y_desc("weight W_ij")
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .draw()?;
        let steps = 100;
        cb.draw_series((0..steps).map(|k| {
            let lo = -max + 2.0 * max * k as f64 / steps as f64;
            let hi = -max + 2.0 * max * (k + 1) as f64 / steps as f64;
            Rectangle::new([(0.0, lo), (1.0, hi)], diverging((lo + hi) / 2.0, max).filled())
        }))?;
        Ok(())
    }
}
