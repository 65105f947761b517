//! Figures 5.4–5.6 from the search's `evaluations` table: correlations of the
//! searched parameters, and how the goal reach depends on four of them.
//!
//! "Successful" is the thesis' criterion: a configuration that reached ≥ 80 % of the
//! test starts (its maximum over episodes and seeds). Where fewer than
//! [`MIN_SUCCESSES`] configurations did, the figures use the best quarter of each
//! delay by mean goal reach instead, and their titles say so.

use super::*;

/// Fewest successful configurations the figures are drawn over.
pub(crate) const MIN_SUCCESSES: usize = 5;

/// The four parameters of fig 5.5 and 5.6 (column, label, axis range).
pub(crate) const FOUR: [(&str, &str); 4] = [
    ("spectral_radius", "spectral radius ρ"),
    ("leaking_rate", "leaking rate a"),
    ("reservoir_sparsity", "reservoir sparsity"),
    ("input_sparsity", "input sparsity"),
];

/// The evaluations, as the figures need them.
pub(crate) struct Evaluations {
    /// column → values, one per configuration.
    pub(crate) columns: BTreeMap<String, Vec<f64>>,
    /// Which configurations count as successful.
    pub(crate) selected: Vec<bool>,
    /// What "selected" means, for titles.
    pub(crate) rule: String,
}

impl Evaluations {
    pub(crate) fn read(df: &DataFrame) -> Result<Evaluations> {
        // A configuration screened out before training (`status` excluded) says
        // nothing about what the parameters do to learning.
        let trained;
        let df = if df.schema().contains("status") {
            use polars_lazy::prelude::{IntoLazy, col, lit};
            trained = df.clone().lazy().filter(col("status").neq(lit("excluded"))).collect()?;
            &trained
        } else {
            df
        };
        let mut columns = BTreeMap::new();
        for name in [
            "delay",
            "size",
            "spectral_radius",
            "leaking_rate",
            "reservoir_sparsity",
            "input_sparsity",
            "mean_goal_reach_pct",
            "max_goal_reach_pct",
        ] {
            let v: Vec<f64> = match df.column(name)?.dtype() {
                DataType::Int64 => ints(df, name)?.into_iter().map(|v| v.unwrap_or(0) as f64).collect(),
                _ => floats(df, name)?.into_iter().map(|v| v.unwrap_or(f64::NAN)).collect(),
            };
            columns.insert(name.to_string(), v);
        }
        let max = &columns["max_goal_reach_pct"];
        let n = max.len();
        let reached: Vec<bool> = max.iter().map(|&m| m >= 80.0).collect();
        let count = reached.iter().filter(|&&r| r).count();
        let (selected, rule) = if count >= MIN_SUCCESSES {
            (reached, format!("{count} of {n} configurations reached ≥ 80 %"))
        } else {
            // Per delay: pooled over delays the best quarter would be almost all small
            // delays, and the delay correlations over it an artefact of the choice. A
            // delay where no configuration reached the goal at all has nothing to pick.
            let (mean, delay) = (&columns["mean_goal_reach_pct"], &columns["delay"]);
            let mut delays: Vec<f64> = delay.clone();
            delays.sort_by(f64::total_cmp);
            delays.dedup();
            let mut sel = vec![false; n];
            for d in &delays {
                let mut order: Vec<usize> = (0..n).filter(|&i| delay[i] == *d).collect();
                order.sort_by(|&a, &b| mean[b].total_cmp(&mean[a]).then(a.cmp(&b)));
                let k = order.len().div_ceil(4);
                for &i in order.iter().take(k).filter(|&&i| mean[i] > 0.0) {
                    sel[i] = true;
                }
            }
            let k = sel.iter().filter(|&&s| s).count();
            let best = max.iter().copied().fold(0.0f64, f64::max);
            (
                sel,
                format!(
                    "{count} of {n} configurations reached 80 % (best: {best:.0} %); shown instead: each delay's best quarter by mean goal reach ({k})"
                ),
            )
        };
        Ok(Evaluations {
            columns,
            selected,
            rule,
        })
    }

    /// The values of `column` over the selected configurations.
    pub(crate) fn picked(&self, column: &str) -> Vec<f64> {
        self.columns[column]
            .iter()
            .zip(&self.selected)
            .filter(|(_, s)| **s)
            .map(|(v, _)| *v)
            .collect()
    }
}

/// The area below a title of one or more lines (plotters draws no line breaks).
fn titled<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, title: &str) -> Result<DrawingArea<DB, Shift>>
where
    DB::ErrorType: 'static,
{
    let mut area = root.clone();
    for (i, line) in title.lines().enumerate() {
        area = area.titled(line, ("sans-serif", if i == 0 { 20 } else { 15 }))?;
    }
    Ok(area)
}

/// One panel over a parameter's range [0, 1] and y ∈ [0, y_max], integer y ticks.
fn unit_panel<'a, DB: DrawingBackend>(
    area: &'a DrawingArea<DB, Shift>,
    x_desc: &str,
    y_desc: &str,
    y_max: f64,
) -> Result<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>>
where
    DB::ErrorType: 'static,
{
    let mut chart = ChartBuilder::on(area)
        .margin(12)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(0f64..1f64, 0f64..y_max)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .y_label_formatter(&|y| format!("{y:.0}"))
        .light_line_style(WHITE.mix(0.0))
        .label_style(("sans-serif", 13))
        .axis_desc_style(("sans-serif", 15))
        .draw()?;
    Ok(chart)
}

/// Pearson correlation; NaN when either side is constant.
pub(crate) fn pearson(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len()) as f64;
    if n < 2.0 {
        return f64::NAN;
    }
    let (ma, mb) = (a.iter().sum::<f64>() / n, b.iter().sum::<f64>() / n);
    let (mut sab, mut saa, mut sbb) = (0.0, 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        sab += (x - ma) * (y - mb);
        saa += (x - ma) * (x - ma);
        sbb += (y - mb) * (y - mb);
    }
    if saa == 0.0 || sbb == 0.0 {
        f64::NAN
    } else {
        sab / (saa * sbb).sqrt()
    }
}

/// Fig 5.4: the correlation matrix of the searched parameters, the delay and the
/// goal reach over the selected configurations.
pub(crate) struct Correlations {
    pub(crate) title: String,
    pub(crate) labels: Vec<String>,
    pub(crate) r: Vec<Vec<f64>>,
}

impl Correlations {
    pub(crate) fn new(title: String, e: &Evaluations) -> Correlations {
        let vars = [
            ("spectral_radius", "spectral rad. ρ"),
            ("leaking_rate", "leaking rate a"),
            ("size", "size N"),
            ("reservoir_sparsity", "W sparsity"),
            ("input_sparsity", "W_in sparsity"),
            ("delay", "delay d"),
            ("mean_goal_reach_pct", "goal reach"),
        ];
        let data: Vec<Vec<f64>> = vars.iter().map(|(c, _)| e.picked(c)).collect();
        let r = data
            .iter()
            .map(|a| data.iter().map(|b| pearson(a, b)).collect())
            .collect();
        Correlations {
            title,
            labels: vars.iter().map(|(_, l)| l.to_string()).collect(),
            r,
        }
    }
}

impl Figure for Correlations {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        use plotters::style::text_anchor::{HPos, Pos, VPos};
        let root = titled(root, &self.title)?;
        // A colour bar on the right says what the colours mean.
        let (root, bar) = root.split_horizontally(root.dim_in_pixel().0.saturating_sub(110));
        let mut scale = ChartBuilder::on(&bar)
            .margin_top(30)
            .margin_bottom(60)
            .margin_right(40)
            .y_label_area_size(40)
            .build_cartesian_2d(0f64..1f64, -1f64..1f64)?;
        scale
            .configure_mesh()
            .disable_mesh()
            .disable_x_axis()
            .y_labels(5)
            .y_desc("Pearson r")
            .y_label_formatter(&|y| format!("{y:.1}"))
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 14))
            .draw()?;
        scale.draw_series((0..100).map(|k| {
            let (lo, hi) = (-1.0 + k as f64 * 0.02, -1.0 + (k + 1) as f64 * 0.02);
            Rectangle::new(
                [(0.0, lo), (1.0, hi)],
                matrices::diverging(0.5 * (lo + hi), 1.0).filled(),
            )
        }))?;
        let n = self.labels.len() as i32;
        let (lx, ly) = (self.labels.clone(), self.labels.clone());
        // Segmented axes put each label at the centre of its cell; row 0 on top.
        let mut chart = ChartBuilder::on(&root)
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(120)
            .build_cartesian_2d((0..n - 1).into_segmented(), (0..n - 1).into_segmented())?;
        let name = |labels: &[String], i: i32| labels.get(i as usize).cloned().unwrap_or_default();
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(n as usize)
            .y_labels(n as usize)
            .x_label_formatter(&move |v| match v {
                SegmentValue::CenterOf(i) => name(&lx, *i),
                _ => String::new(),
            })
            .y_label_formatter(&move |v| match v {
                SegmentValue::CenterOf(i) => name(&ly, n - 1 - *i),
                _ => String::new(),
            })
            .label_style(("sans-serif", 14))
            .draw()?;
        for i in 0..n {
            for j in 0..n {
                let v = self.r[i as usize][j as usize];
                let y = n - 1 - i;
                let fill = if v.is_nan() {
                    RGBColor(230, 230, 230)
                } else {
                    matrices::diverging(v, 1.0)
                };
                chart.draw_series(std::iter::once(Rectangle::new(
                    [
                        (SegmentValue::Exact(j), SegmentValue::Exact(y)),
                        (SegmentValue::Exact(j + 1), SegmentValue::Exact(y + 1)),
                    ],
                    fill.filled(),
                )))?;
                let text = if v.is_nan() {
                    "–".to_string()
                } else {
                    format!("{v:.2}")
                };
                let style = ("sans-serif", 16)
                    .into_font()
                    .color(&BLACK)
                    .pos(Pos::new(HPos::Center, VPos::Center));
                chart.draw_series(std::iter::once(Text::new(
                    text,
                    (SegmentValue::CenterOf(j), SegmentValue::CenterOf(y)),
                    style,
                )))?;
            }
        }
        Ok(())
    }
}

/// Fig 5.5: per parameter, how many configurations fell in each tenth of its range
/// (all, and the selected ones).
pub(crate) struct Histograms {
    pub(crate) title: String,
    /// (label, counts of all, counts of selected) per parameter, 10 bins over [0, 1].
    pub(crate) panels: Vec<(String, Vec<u32>, Vec<u32>)>,
}

fn bin(v: f64) -> usize {
    ((v * 10.0) as usize).min(9)
}

impl Histograms {
    pub(crate) fn new(title: String, e: &Evaluations) -> Histograms {
        let panels = FOUR
            .iter()
            .map(|(c, label)| {
                let mut all = vec![0u32; 10];
                let mut sel = vec![0u32; 10];
                for (v, s) in e.columns[*c].iter().zip(&e.selected) {
                    if v.is_finite() {
                        all[bin(*v)] += 1;
                        if *s {
                            sel[bin(*v)] += 1;
                        }
                    }
                }
                (label.to_string(), all, sel)
            })
            .collect();
        Histograms { title, panels }
    }
}

impl Figure for Histograms {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let root = titled(root, &self.title)?;
        let top = self
            .panels
            .iter()
            .flat_map(|p| p.1.iter())
            .copied()
            .max()
            .unwrap_or(1)
            .max(1) as f64;
        for (area, (label, all, sel)) in root.split_evenly((2, 2)).iter().zip(&self.panels) {
            // Head room above the tallest bar, so that the legend covers none.
            let mut chart = unit_panel(area, label, "configurations", top * 1.45)?;
            let bars = |counts: &Vec<u32>, c: RGBColor, inset: f64| {
                counts
                    .iter()
                    .enumerate()
                    .map(|(k, &n)| {
                        let x0 = k as f64 / 10.0 + inset;
                        Rectangle::new([(x0, 0.0), (x0 + 0.1 - 2.0 * inset, n as f64)], c.filled())
                    })
                    .collect::<Vec<_>>()
            };
            chart
                .draw_series(bars(all, RGBColor(190, 190, 190), 0.005))?
                .label("all evaluated")
                .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], RGBColor(190, 190, 190).filled()));
            chart
                .draw_series(bars(sel, colour(0), 0.02))?
                .label("selected")
                .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 14, y + 5)], colour(0).filled()));
            legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        }
        Ok(())
    }
}

/// One tenth of a parameter's range: (centre, mean, std, configurations).
pub(crate) type Bin = (f64, f64, f64, usize);

/// Fig 5.6: per parameter, mean ± std of the selected configurations' mean goal
/// reach in each tenth of the range.
pub(crate) struct Trends {
    pub(crate) title: String,
    /// (label, bins) per parameter.
    pub(crate) panels: Vec<(String, Vec<Bin>)>,
}

impl Trends {
    pub(crate) fn new(title: String, e: &Evaluations) -> Trends {
        let goal = e.picked("mean_goal_reach_pct");
        let panels = FOUR
            .iter()
            .map(|(c, label)| {
                let x = e.picked(c);
                let mut groups: Vec<Vec<f64>> = vec![Vec::new(); 10];
                for (v, g) in x.iter().zip(&goal) {
                    if v.is_finite() {
                        groups[bin(*v)].push(*g);
                    }
                }
                let pts = groups
                    .iter()
                    .enumerate()
                    .filter(|(_, g)| !g.is_empty())
                    .map(|(k, g)| {
                        let n = g.len() as f64;
                        let m = g.iter().sum::<f64>() / n;
                        let sd = if g.len() > 1 {
                            (g.iter().map(|v| (v - m) * (v - m)).sum::<f64>() / (n - 1.0)).sqrt()
                        } else {
                            0.0
                        };
                        (k as f64 / 10.0 + 0.05, m, sd, g.len())
                    })
                    .collect();
                (label.to_string(), pts)
            })
            .collect();
        Trends { title, panels }
    }
}

impl Figure for Trends {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let root = titled(root, &self.title)?;
        let top = self
            .panels
            .iter()
            .flat_map(|p| p.1.iter())
            .map(|p| p.1 + p.2)
            .fold(10.0f64, f64::max);
        let y_max = ((top * 1.1 / 10.0).ceil() * 10.0).min(105.0);
        for (area, (label, pts)) in root.split_evenly((2, 2)).iter().zip(&self.panels) {
            let mut chart = unit_panel(area, label, "mean goal reach [%]", y_max)?;
            let points: Vec<BarPoint> = pts.iter().map(|&(x, m, s, _)| (x, m, Some((m - s, m + s)))).collect();
            line_with_error_bars(&mut chart, &points, "mean ± std per tenth of the range", colour(0))?;
            legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        }
        Ok(())
    }
}
