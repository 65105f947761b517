//! Line charts over delay, reservoir size and episodes (fig 5.7–5.10, 5.5.2, 5.5.3).

use super::*;
use plotters::element::DashedPathElement;

/// One line series per learner over delay (fig 5.7, 5.8, 5.5.2, 5.5.3).
#[derive(Clone)]
pub(super) struct ByDelay {
    pub(super) title: String,
    pub(super) y_desc: String,
    /// learner → (delay, value, optional (low, high) bar)
    pub(super) series: BTreeMap<String, Vec<BarPoint>>,
    pub(super) x_max: f64,
    /// (delay, reachable %): the ceiling set by starts lost during the delay.
    pub(super) bound: Vec<(f64, f64)>,
    /// (delay, %): what a beam search with the exact model reaches (a lower bound on
    /// the true ceiling).
    pub(super) oracle: Vec<(f64, f64)>,
    /// (delay, %): the best policy that learns nothing (a constant, random or null
    /// force), drawn as a band from 0: a learner inside it has shown nothing.
    pub(super) floor: Vec<(f64, f64)>,
    /// A level the thesis states for every delay, drawn as a line with its label.
    pub(super) thesis: Option<(f64, &'static str)>,
    /// Delays up to this are drawn again on the right with a y axis fitted to the
    /// learners, where curves that overlap near the floor on a 0–100 axis separate.
    pub(super) zoom: Option<f64>,
}

/// Legend labels of the reference lines, shared by the series and the legend's sizing.
const BOUND_LABEL: &str = "upper bound: starts not lost during the delay";
const ORACLE_LABEL: &str = "oracle: beam search with the exact model";
const FLOOR_LABEL: &str = "floor: best of constant, random, null force";

/// The height of a legend row: 20 px, or less, down to 12, so that `entries` rows fit
/// in `space` pixels.
fn key_row(space: i32, entries: usize) -> i32 {
    (space / entries.max(1) as i32).clamp(12, 20)
}

impl Figure for ByDelay {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        // With a zoom the left panel is too narrow for a legend that hides nothing:
        // the legend goes below the zoom, outside every plotting area.
        let (main, side, key) = match self.zoom {
            Some(_) => {
                let area = root.titled(&self.title, caption_font(root, &self.title))?;
                let (left, right) = area.split_horizontally(area.dim_in_pixel().0 * 64 / 100);
                let (zoom, key) = right.split_vertically(right.dim_in_pixel().1 * 52 / 100);
                (left, Some(zoom), Some(key))
            }
            None => (root.clone(), None, None),
        };
        let title = if self.zoom.is_some() { "" } else { self.title.as_str() };
        let mut chart = percent_chart(
            &main,
            title,
            (self.x_max, 105.0),
            "action delay d [cycles]",
            self.y_desc.as_str(),
        )?;
        if let (Some(side), Some(zx)) = (side.as_ref(), self.zoom) {
            self.draw_zoom(side, zx)?;
        }
        if !self.floor.is_empty() {
            let fill = RGBColor(150, 150, 150).mix(0.3);
            chart
                .draw_series(AreaSeries::new(self.floor.iter().copied(), 0.0, fill.filled()))?
                .label(FLOOR_LABEL)
                .legend(move |(x, y)| Rectangle::new([(x, y - 6), (x + 24, y + 6)], fill.filled()));
        }
        if let Some((level, label)) = self.thesis {
            let style = RGBColor(200, 0, 0).stroke_width(1);
            chart
                .draw_series(DashedLineSeries::new(
                    [(0.0, level), (self.x_max + 1.0, level)],
                    12,
                    4,
                    style,
                ))?
                .label(label)
                .legend(move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 24, y)], 12, 4, style));
        }
        // Legend glyphs are dashed and dotted as the lines are.
        if !self.bound.is_empty() {
            let style = BLACK.stroke_width(2);
            chart
                .draw_series(DashedLineSeries::new(self.bound.iter().copied(), 8, 6, style))?
                .label(BOUND_LABEL)
                .legend(move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 24, y)], 8, 6, style));
        }
        if !self.oracle.is_empty() {
            let style = RGBColor(90, 90, 90).stroke_width(2);
            chart
                .draw_series(DashedLineSeries::new(self.oracle.iter().copied(), 2, 4, style))?
                .label(ORACLE_LABEL)
                .legend(move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 24, y)], 2, 4, style));
        }
        let colours = learner_colours(&self.series.keys().collect::<Vec<_>>());
        for ((learner, points), c) in self.series.iter().zip(&colours) {
            line_with_error_bars(&mut chart, points, learner, *c)?;
        }
        if let Some(key) = key {
            return self.draw_key(&key, &colours);
        }
        // Place the legend where it hides least: the lines, their ± bars, the ceiling
        // and the oracle (on near-upright starts the oracle drops in the upper right).
        let mut lines: Vec<Vec<(f64, f64)>> = vec![self.bound.clone(), self.oracle.clone(), self.floor.clone()];
        if let Some((level, _)) = self.thesis {
            lines.push(vec![(0.0, level), (self.x_max + 1.0, level)]);
        }
        for points in self.series.values() {
            lines.push(points.iter().map(|p| (p.0, p.1)).collect());
            for &(x, _, e) in points {
                if let Some((lo, hi)) = e {
                    lines.push(vec![(x, lo.max(0.0)), (x, hi.min(100.0))]);
                }
            }
        }
        let mut labels: Vec<&str> = self.series.keys().map(String::as_str).collect();
        if !self.floor.is_empty() {
            labels.push(FLOOR_LABEL);
        }
        if let Some((_, label)) = self.thesis {
            labels.push(label);
        }
        if !self.bound.is_empty() {
            labels.push(BOUND_LABEL);
        }
        if !self.oracle.is_empty() {
            labels.push(ORACLE_LABEL);
        }
        let (px, py) = chart.plotting_area().get_pixel_range();
        let position = clearest_legend_position(
            &lines,
            (0.0, self.x_max + 1.0),
            (0.0, 105.0),
            ((px.end - px.start) as f64, (py.end - py.start) as f64),
            &labels,
        );
        legend(&mut chart, position)?;
        Ok(())
    }
}

impl ByDelay {
    /// The same figure at delays up to `d` only: the main panels show d ≤ 10, where
    /// something happens; the whole range goes to an appendix figure.
    pub(super) fn up_to(&self, d: f64) -> ByDelay {
        let inside = |p: &(f64, f64)| p.0 <= d + 1e-9;
        let mut f = self.clone();
        for points in f.series.values_mut() {
            points.retain(|p| p.0 <= d + 1e-9);
        }
        f.bound.retain(inside);
        f.oracle.retain(inside);
        f.floor.retain(inside);
        f.x_max = f.x_max.min(d);
        f
    }

    /// The legend in an area of its own, in the order the in-chart legend has: the
    /// reference lines, then the learners.
    fn draw_key<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, colours: &[RGBColor]) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        enum Glyph {
            Band(RGBAColor),
            Dashed(ShapeStyle, u32, u32),
            Line(RGBColor, super::looks::Look),
        }
        let mut entries: Vec<(Glyph, &str)> = Vec::new();
        if !self.floor.is_empty() {
            entries.push((Glyph::Band(RGBColor(150, 150, 150).mix(0.3)), FLOOR_LABEL));
        }
        if let Some((_, label)) = self.thesis {
            entries.push((Glyph::Dashed(RGBColor(200, 0, 0).stroke_width(1), 12, 4), label));
        }
        if !self.bound.is_empty() {
            entries.push((Glyph::Dashed(BLACK.stroke_width(2), 8, 6), BOUND_LABEL));
        }
        if !self.oracle.is_empty() {
            entries.push((Glyph::Dashed(RGBColor(90, 90, 90).stroke_width(2), 2, 4), ORACLE_LABEL));
        }
        for (learner, &c) in self.series.keys().zip(colours) {
            entries.push((Glyph::Line(c, super::looks::look(learner)), learner.as_str()));
        }
        let (w, h) = area.dim_in_pixel();
        let (x0, y0) = (16i32, 24i32);
        // Rows of 20 px in 14 px type, tighter only when the entries would not fit
        // (nine learners below the two panels of a figure under both readings).
        let row = key_row(h as i32 - y0 - 10, entries.len());
        let font = ("sans-serif", (row * 7 / 10).clamp(10, 14)).into_font();
        let height = row * entries.len() as i32 + 12;
        let width = w as i32 - 2 * x0 + 8;
        area.draw(&Rectangle::new(
            [(x0 - 8, y0 - 6), (x0 - 8 + width, (y0 - 6 + height).min(h as i32 - 2))],
            BLACK.stroke_width(1),
        ))?;
        for (i, (glyph, label)) in entries.iter().enumerate() {
            let y = y0 + row * i as i32 + row / 2 - 4;
            let (a, b) = ((x0, y), (x0 + 24, y));
            match glyph {
                Glyph::Band(c) => area.draw(&Rectangle::new([(x0, y - 6), (x0 + 24, y + 6)], c.filled()))?,
                Glyph::Dashed(style, size, gap) => {
                    area.draw(&DashedPathElement::new(vec![a, b], *size, *gap, *style))?
                }
                Glyph::Line(c, look) => area.draw(&super::looks::Mark {
                    at: (x0 + 12, y),
                    look: *look,
                    colour: *c,
                    line: true,
                })?,
            }
            let style = font.clone().color(&BLACK).pos(plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Left,
                plotters::style::text_anchor::VPos::Center,
            ));
            area.draw(&Text::new(label.to_string(), (x0 + 32, y), style))?;
        }
        Ok(())
    }

    /// The zoomed panel: delays up to `zx`, y up to just above the learners' points
    /// (bars reaching higher are cut at the top).
    fn draw_zoom<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>, zx: f64) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let inside = |x: f64| x <= zx + 1e-9;
        let top = self
            .series
            .values()
            .flatten()
            .filter(|p| inside(p.0))
            .map(|p| p.1)
            .chain(self.floor.iter().filter(|p| inside(p.0)).map(|p| p.1))
            .fold(4.0f64, f64::max);
        let y_max = ((top * 1.15 / 5.0).ceil() * 5.0).min(105.0);
        let mut z = percent_chart(
            area,
            // The y range is named only where it zooms in.
            &if y_max < 100.0 {
                format!("zoom: d ≤ {zx:.0}, goal reach ≤ {y_max:.0} %")
            } else {
                format!("zoom: d ≤ {zx:.0}")
            },
            (zx, y_max),
            "action delay d [cycles]",
            "",
        )?;
        if !self.floor.is_empty() {
            let fill = RGBColor(150, 150, 150).mix(0.3);
            let pts: Vec<(f64, f64)> = self.floor.iter().copied().filter(|p| inside(p.0)).collect();
            z.draw_series(AreaSeries::new(pts, 0.0, fill.filled()))?;
        }
        let colours = learner_colours(&self.series.keys().collect::<Vec<_>>());
        for ((learner, points), c) in self.series.iter().zip(colours) {
            let pts: Vec<BarPoint> = points
                .iter()
                .filter(|p| inside(p.0))
                .map(|&(x, y, bar)| (x, y, bar.map(|(lo, hi)| (lo, hi.min(y_max)))))
                .collect();
            line_with_error_bars(&mut z, &pts, learner, c)?;
        }
        Ok(())
    }
}

/// Fig 5.9: the learning curves above, the growth of the batch below (how many
/// training patterns each learner had: a reservoir's washout can starve it).
pub(super) struct CurvesWithBatch {
    pub(super) curves: Curves,
    /// learner → (episode, mean batch size over seeds)
    pub(super) batch: BTreeMap<String, Vec<(f64, f64)>>,
}

impl Figure for CurvesWithBatch {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let (top, bottom) = root.split_vertically(SIZE.1 * 2 / 3);
        self.curves.draw(&top)?;
        let max = self.batch.values().flatten().map(|p| p.1).fold(1.0, f64::max);
        let mut chart = ChartBuilder::on(&bottom)
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(64)
            .build_cartesian_2d(0f64..self.curves.episodes + 1.0, 0f64..max * 1.05)?;
        chart
            .configure_mesh()
            .x_desc("training episode")
            .y_desc("patterns in the batch")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_label_formatter(&|y| format!("{y:.0}"))
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 15))
            .draw()?;
        let colours = learner_colours(&self.batch.keys().collect::<Vec<_>>());
        for (pts, c) in self.batch.values().zip(colours) {
            chart.draw_series(LineSeries::new(pts.iter().copied(), c.stroke_width(2)))?;
        }
        Ok(())
    }
}

/// Max goal reach against reservoir size, one line per delay (§5.5.3).
pub(super) struct BySize {
    pub(super) title: String,
    /// delay → (size, mean, std)
    pub(super) series: BTreeMap<i64, Vec<(f64, f64, f64)>>,
    pub(super) max_size: f64,
}

impl Figure for BySize {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, caption_font(root, &self.title))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(64)
            .build_cartesian_2d((10f64..self.max_size * 1.5).log_scale(), 0f64..105f64)?;
        chart
            .configure_mesh()
            .x_desc("reservoir size N [units] (log scale)")
            .y_desc("max over episodes of goal reach [%], mean ± std")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_label_formatter(&|y| format!("{y:.0}"))
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .draw()?;
        for (i, (delay, pts)) in self.series.iter().enumerate() {
            let points: Vec<BarPoint> = pts.iter().map(|&(x, y, e)| (x, y, Some((y - e, y + e)))).collect();
            line_with_error_bars(&mut chart, &points, &format!("delay {delay}"), colour(i))?;
        }
        legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        Ok(())
    }
}

/// Mean ± std learning curves (fig 5.9, 5.11).
pub(super) struct Curves {
    pub(super) title: String,
    /// learner → (episode, mean, std)
    pub(super) series: BTreeMap<String, Vec<(f64, f64, f64)>>,
    pub(super) episodes: f64,
    /// Top of the y axis [%] (105 unless a figure shares a tighter range).
    pub(super) y_max: f64,
    /// Draw the legend (panels after the first leave it out).
    pub(super) legend: bool,
    /// The share of test starts not lost during the delay [%], drawn as a dashed line.
    pub(super) ceiling: Option<f64>,
    /// What the y axis measures.
    pub(super) y_desc: &'static str,
    /// One thin line per seed, (episode, value), under the mean: where a mean ± std
    /// would hide that one seed learned and the others did not.
    pub(super) seeds: Vec<Vec<(f64, f64)>>,
}

impl Figure for Curves {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let mut chart = percent_chart(
            root,
            &self.title,
            (self.episodes, self.y_max),
            "training episode",
            self.y_desc,
        )?;
        let colours = learner_colours(&self.series.keys().collect::<Vec<_>>());
        let thin = RGBColor(120, 120, 120).mix(0.45);
        for (k, pts) in self.seeds.iter().enumerate() {
            let line = chart.draw_series(LineSeries::new(pts.iter().copied(), thin.stroke_width(1)))?;
            if k == 0 {
                line.label("one seed each")
                    .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], thin.stroke_width(1)));
            }
        }
        for ((learner, pts), c) in self.series.iter().zip(colours) {
            let upper = pts.iter().map(|p| (p.0, (p.1 + p.2).min(100.0)));
            let lower = pts.iter().rev().map(|p| (p.0, (p.1 - p.2).max(0.0)));
            chart.draw_series(std::iter::once(Polygon::new(
                upper.chain(lower).collect::<Vec<_>>(),
                c.mix(0.18),
            )))?;
            chart
                .draw_series(LineSeries::new(pts.iter().map(|p| (p.0, p.1)), c.stroke_width(2)))?
                .label(learner.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3)));
        }
        if let Some(c) = self.ceiling {
            let style = BLACK.stroke_width(2);
            chart
                .draw_series(DashedLineSeries::new([(0.0, c), (self.episodes + 1.0, c)], 8, 6, style))?
                .label(BOUND_LABEL)
                .legend(move |(x, y)| DashedPathElement::new(vec![(x, y), (x + 24, y)], 8, 6, style));
        }
        if self.legend {
            legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
        }
        Ok(())
    }
}

/// The search in two panels: left, the best configuration raced on every seed so far
/// against the configurations proposed, averaged over delays; right, the incumbent
/// each search adopted, per delay. One line per strategy (model-based thick, random thin), so the
/// figure stays readable at 30 delays.
pub(super) struct SearchProgress {
    pub(super) title: String,
    /// strategy → [(configurations proposed, mean over delays of the best so far)]
    pub(super) progress: Vec<(String, Vec<(f64, f64)>)>,
    /// strategy → [(delay, the incumbent's mean goal reach)]
    pub(super) per_delay: Vec<(String, Vec<(f64, f64)>)>,
    pub(super) x_max: f64,
    pub(super) d_max: f64,
    pub(super) y_max: f64,
}

impl Figure for SearchProgress {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let root = root.titled(&self.title, caption_font(root, &self.title))?;
        let areas = root.split_evenly((1, 2));
        let style = |i: usize, name: &str| colour(i).stroke_width(if name.starts_with("smac") { 3 } else { 1 });
        // Ours is SMAC-style (random forest, expected improvement), not SMAC itself.
        let shown = |name: &str| match name {
            "smac" => "SMAC-style (model-based)".to_string(),
            "random" => "random search".to_string(),
            other => other.to_string(),
        };
        let mut left = percent_chart(
            &areas[0],
            "best so far (raced on every seed), mean over delays",
            (self.x_max, self.y_max),
            "configurations proposed",
            "best mean goal reach so far [%]",
        )?;
        for (i, (name, pts)) in self.progress.iter().enumerate() {
            let st = style(i, name);
            left.draw_series(LineSeries::new(pts.iter().copied(), st))?
                .label(shown(name))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], st));
        }
        legend(&mut left, SeriesLabelPosition::UpperRight)?;
        let mut right = percent_chart(
            &areas[1],
            "incumbent after the whole budget",
            (self.d_max, self.y_max),
            "action delay d [cycles]",
            "incumbent's mean goal reach [%]",
        )?;
        for (i, (name, pts)) in self.per_delay.iter().enumerate() {
            let st = style(i, name);
            right
                .draw_series(LineSeries::new(pts.iter().copied(), st))?
                .label(shown(name))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], st));
            right.draw_series(pts.iter().map(|&p| Circle::new(p, 3, st.filled())))?;
        }
        legend(&mut right, SeriesLabelPosition::UpperRight)?;
        Ok(())
    }
}

/// Learning curves side by side, one panel per delay (the precision check).
pub(super) struct CurvePanels {
    pub(super) title: String,
    pub(super) panels: Vec<Curves>,
}

impl Figure for CurvePanels {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let root = root.titled(&self.title, caption_font(root, &self.title))?;
        let n = self.panels.len().max(1);
        // Up to three side by side; more in two rows.
        let grid = if n <= 3 { (1, n) } else { (2, n.div_ceil(2)) };
        let areas = root.split_evenly(grid);
        for (area, panel) in areas.iter().zip(&self.panels) {
            panel.draw(area)?;
        }
        Ok(())
    }
}

/// Episodes to 80 % per seed; seeds that never get there are crosses on a labelled
/// "never" row above the axis.
pub(super) struct ToEighty {
    pub(super) title: String,
    /// learner → (delay, first episode or None)
    pub(super) series: BTreeMap<String, Vec<(f64, Option<f64>)>>,
    pub(super) x_max: f64,
    pub(super) within: f64,
}

impl Figure for ToEighty {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let never = self.within + 10.0;
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, caption_font(root, &self.title))
            .margin(16)
            .x_label_area_size(48)
            .y_label_area_size(64)
            .build_cartesian_2d(0f64..self.x_max + 1.0, 0f64..never + 8.0)?;
        let within = self.within;
        chart
            .configure_mesh()
            .x_desc("action delay d [cycles]")
            .y_desc("first episode with goal reach ≥ 80 %")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .light_line_style(WHITE.mix(0.0))
            .y_label_formatter(&move |y| {
                if (*y - never).abs() < 1e-9 {
                    "never".into()
                } else if *y > within {
                    String::new()
                } else {
                    format!("{y:.0}")
                }
            })
            .label_style(("sans-serif", 15))
            .axis_desc_style(("sans-serif", 17))
            .draw()?;
        // Seeds that never reach 80 % sit on a row of their own above the axis' last
        // tick, drawn as crosses and labelled, so that no one reads them as an episode.
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, never), (self.x_max + 1.0, never)],
            BLACK.mix(0.3),
        )))?;
        chart.draw_series(std::iter::once(Text::new(
            format!("× never within {within:.0} episodes"),
            (0.3, never + 6.0),
            ("sans-serif", 14),
        )))?;
        let n = self.series.len().max(1) as f64;
        let colours = learner_colours(&self.series.keys().collect::<Vec<_>>());
        for (i, ((learner, pts), c)) in self.series.iter().zip(colours).enumerate() {
            let dx = (i as f64 - (n - 1.0) / 2.0) * 0.18;
            let reached: Vec<(f64, f64)> = pts.iter().filter_map(|(d, e)| e.map(|e| (d + dx, e))).collect();
            let missed: Vec<(f64, f64)> = pts
                .iter()
                .filter(|(_, e)| e.is_none())
                .map(|(d, _)| (d + dx, never))
                .collect();
            chart
                .draw_series(reached.iter().map(|p| Circle::new(*p, 4, c.filled())))?
                .label(learner.as_str())
                .legend(move |(x, y)| Circle::new((x + 12, y), 4, c.filled()));
            chart.draw_series(missed.iter().map(|p| Cross::new(*p, 4, c.stroke_width(2))))?;
        }
        // Below the "never" row, which runs along the top.
        legend(&mut chart, SeriesLabelPosition::MiddleRight)?;
        Ok(())
    }
}

/// Figures one above the other under one title: fig 5.7 or 5.8 under the literal
/// reading above the same under the second, so that the readings share the x axis,
/// the learners' colours and the reader's eye.
pub(super) struct Stacked<F> {
    pub(super) title: String,
    pub(super) rows: Vec<F>,
}

impl<F: Figure> Figure for Stacked<F> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let area = root.titled(&self.title, ("sans-serif", 22))?;
        for (row, part) in self.rows.iter().zip(area.split_evenly((self.rows.len().max(1), 1))) {
            row.draw(&part)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::key_row;

    #[test]
    fn a_legend_row_shrinks_only_when_its_entries_would_not_fit() {
        assert_eq!(key_row(400, 10), 20);
        assert_eq!(key_row(232, 13), 17);
        assert!(key_row(232, 13) * 13 <= 232);
        assert_eq!(key_row(50, 13), 12);
    }
}
