//! The `memory-capacity` figure (issue 19): how much input history the reservoirs
//! hold. Left, MC_k against the delay k for chosen reservoirs; right, the total MC
//! against the reservoir size with the bound MC = N.

use anyhow::Result;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;

use super::canvas::{Figure, colour, legend};

/// A labelled series of (N, mean total MC, std) points.
pub(super) type SizeSeries = (String, Vec<(f64, f64, f64)>);

pub(super) struct Capacity {
    pub(super) title: String,
    /// (label, (k, mean MC_k over draws)), in the tables' order.
    pub(super) curves: Vec<(String, Vec<(f64, f64)>)>,
    /// (label, (N, mean total MC, std)), in the tables' order.
    pub(super) by_size: Vec<SizeSeries>,
}

impl Figure for Capacity {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let root = root.titled(&self.title, ("sans-serif", 20))?;
        let (left, right) = root.split_horizontally(root.dim_in_pixel().0 / 2);
        let k_max = self.curves.iter().flat_map(|c| &c.1).map(|p| p.0).fold(1.0, f64::max);
        let y_max = self
            .curves
            .iter()
            .flat_map(|c| &c.1)
            .map(|p| p.1)
            .fold(0.0, f64::max)
            .max(0.1)
            * 1.1;
        let mut chart = ChartBuilder::on(&left)
            .caption("MC_k: decodable share of u(t − k)", ("sans-serif", 17))
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(56)
            .build_cartesian_2d(0f64..k_max + 1.0, 0f64..y_max)?;
        chart
            .configure_mesh()
            .x_desc("delay k [steps]")
            .y_desc("MC_k per input (squared correlation; mean over inputs)")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_label_formatter(&|y| format!("{y:.1}"))
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 15))
            .draw()?;
        for (i, (label, pts)) in self.curves.iter().enumerate() {
            let c = colour(i);
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))?
                .label(label.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
        }
        // The curves fall to 0 within about 20 steps: the right half is free.
        legend(&mut chart, SeriesLabelPosition::MiddleRight)?;

        let n_max = self.by_size.iter().flat_map(|c| &c.1).map(|p| p.0).fold(10.0, f64::max);
        let top = n_max * 1.5;
        let mut chart = ChartBuilder::on(&right)
            .caption("total MC against size (log-log)", ("sans-serif", 17))
            .margin(16)
            .x_label_area_size(44)
            .y_label_area_size(56)
            .build_cartesian_2d((5f64..top).log_scale(), (0.5f64..top).log_scale())?;
        chart
            .configure_mesh()
            .x_desc("reservoir size N [units]")
            .y_desc("total MC = Σ over inputs and k, mean ± std over draws")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_label_formatter(&|y| format!("{y:.0}"))
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 15))
            .draw()?;
        let bound = BLACK.mix(0.6);
        chart
            .draw_series(DashedLineSeries::new(
                [(5.0, 5.0), (top, top)],
                6,
                4,
                bound.stroke_width(1),
            ))?
            .label("bound MC = N")
            .legend(move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 20, y)], 6, 4, bound.stroke_width(1)));
        for (i, (label, pts)) in self.by_size.iter().enumerate() {
            let c = colour(i);
            chart
                .draw_series(LineSeries::new(pts.iter().map(|p| (p.0, p.1)), c.stroke_width(2)))?
                .label(label.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2)));
            chart.draw_series(pts.iter().map(|&(x, y, _)| Circle::new((x, y), 3, c.filled())))?;
            chart.draw_series(
                pts.iter()
                    .filter(|p| p.2.is_finite())
                    .map(|&(x, y, s)| PathElement::new(vec![(x, (y - s).max(0.5)), (x, y + s)], c.stroke_width(1))),
            )?;
        }
        legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
        Ok(())
    }
}
