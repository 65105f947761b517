//! Figures, drawn from the aggregated tables on disk (never from in-memory state the
//! tables do not hold), as PNG and SVG under `figures/`, each with a sidecar JSON
//! naming the tables (and their BLAKE3) and the cells it came from. Text is rendered
//! from the bundled DejaVu Sans, so a PNG looks the same on every machine.

use std::collections::BTreeMap;
use std::fs::File;
use std::path::{Path, PathBuf};
use std::sync::Once;

use anyhow::{Context, Result, anyhow};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use polars::prelude::*;

use crate::targets::Target;

/// Pixel size of every figure.
pub const SIZE: (u32, u32) = (1000, 640);

static FONT: Once = Once::new();

fn register_font() {
    FONT.call_once(|| {
        plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            include_bytes!("../assets/DejaVuSans.ttf"),
        )
        .map_err(|_| ())
        .expect("the bundled font parses");
    });
}

/// Read one aggregated table back from its Parquet file.
pub fn read_table(dir: &Path, name: &str) -> Result<DataFrame> {
    let path = dir.join(format!("{name}.parquet"));
    let f = File::open(&path).with_context(|| format!("reading {}", path.display()))?;
    Ok(ParquetReader::new(f).finish()?)
}

fn strings(df: &DataFrame, name: &str) -> Result<Vec<String>> {
    Ok(df
        .column(name)?
        .str()?
        .iter()
        .map(|s| s.unwrap_or_default().to_string())
        .collect())
}

fn ints(df: &DataFrame, name: &str) -> Result<Vec<Option<i64>>> {
    Ok(df.column(name)?.cast(&DataType::Int64)?.i64()?.iter().collect())
}

fn floats(df: &DataFrame, name: &str) -> Result<Vec<Option<f64>>> {
    Ok(df.column(name)?.cast(&DataType::Float64)?.f64()?.iter().collect())
}

/// A colour per learner, stable across figures.
fn colour(i: usize) -> RGBColor {
    const P: [RGBColor; 8] = [
        RGBColor(0, 114, 178),
        RGBColor(213, 94, 0),
        RGBColor(0, 158, 115),
        RGBColor(204, 121, 167),
        RGBColor(230, 159, 0),
        RGBColor(86, 180, 233),
        RGBColor(120, 120, 120),
        RGBColor(240, 228, 66),
    ];
    P[i % P.len()]
}

/// Something that draws itself on any backend.
trait Figure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static;
}

/// `stem` + `.ext` (`with_extension` would eat the `.7` of `fig5.7`).
fn with_suffix(stem: &Path, ext: &str) -> PathBuf {
    let mut s = stem.as_os_str().to_owned();
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

fn render(fig: &impl Figure, stem: &Path) -> Result<Vec<PathBuf>> {
    register_font();
    if let Some(dir) = stem.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let png = with_suffix(stem, "png");
    let svg = with_suffix(stem, "svg");
    {
        let root = BitMapBackend::new(&png, SIZE).into_drawing_area();
        root.fill(&WHITE)?;
        fig.draw(&root)?;
        root.present()?;
    }
    {
        let root = SVGBackend::new(&svg, SIZE).into_drawing_area();
        root.fill(&WHITE)?;
        fig.draw(&root)?;
        root.present()?;
    }
    Ok(vec![png, svg])
}

/// A chart over x ∈ [0, x_max + 1] and a percentage y ∈ [0, 105], with the figures'
/// common fonts, integer tick labels and no minor grid.
fn percent_chart<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    title: &str,
    x_max: f64,
    x_desc: &str,
    y_desc: &str,
) -> Result<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>>
where
    DB::ErrorType: 'static,
{
    let mut chart = ChartBuilder::on(root)
        .caption(title, ("sans-serif", 20))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(0f64..x_max + 1.0, 0f64..105f64)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_label_formatter(&|x| format!("{x:.0}"))
        .y_label_formatter(&|y| format!("{y:.0}"))
        .light_line_style(WHITE.mix(0.0))
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .draw()?;
    Ok(chart)
}

/// The legend box every figure uses.
fn legend<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    position: SeriesLabelPosition,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    chart
        .configure_series_labels()
        .position(position)
        .label_font(("sans-serif", 15))
        .background_style(WHITE.mix(0.9))
        .border_style(BLACK)
        .draw()?;
    Ok(())
}

/// One line series per learner over delay (fig 5.7, 5.8, 5.5.2, 5.5.3).
struct ByDelay {
    title: String,
    y_desc: String,
    /// learner → (delay, value, optional ± half-width)
    series: BTreeMap<String, Vec<(f64, f64, Option<f64>)>>,
    x_max: f64,
}

impl Figure for ByDelay {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let mut chart = percent_chart(
            root,
            &self.title,
            self.x_max,
            "action delay d [cycles]",
            self.y_desc.as_str(),
        )?;
        for (i, (learner, points)) in self.series.iter().enumerate() {
            let c = colour(i);
            for &(x, y, e) in points {
                if let Some(e) = e {
                    chart.draw_series(std::iter::once(PathElement::new(
                        vec![(x, (y - e).max(0.0)), (x, (y + e).min(100.0))],
                        c.stroke_width(2),
                    )))?;
                }
            }
            chart
                .draw_series(LineSeries::new(points.iter().map(|p| (p.0, p.1)), c.stroke_width(2)))?
                .label(learner.as_str())
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3)));
            chart.draw_series(points.iter().map(|p| Circle::new((p.0, p.1), 4, c.filled())))?;
        }
        legend(&mut chart, SeriesLabelPosition::UpperRight)?;
        Ok(())
    }
}

/// Fig 5.9: the learning curves above, the growth of the batch below (how many
/// training patterns each learner had: a reservoir's washout can starve it).
struct CurvesWithBatch {
    curves: Curves,
    /// learner → (episode, mean batch size over seeds)
    batch: BTreeMap<String, Vec<(f64, f64)>>,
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
        for (i, pts) in self.batch.values().enumerate() {
            chart.draw_series(LineSeries::new(pts.iter().copied(), colour(i).stroke_width(2)))?;
        }
        Ok(())
    }
}

/// Max goal reach against reservoir size, one line per delay (§5.5.3).
struct BySize {
    title: String,
    /// delay → (size, mean, std)
    series: BTreeMap<i64, Vec<(f64, f64, f64)>>,
    max_size: f64,
}

impl Figure for BySize {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, ("sans-serif", 20))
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
            let c = colour(i);
            for &(x, y, e) in pts {
                chart.draw_series(std::iter::once(PathElement::new(
                    vec![(x, (y - e).max(0.0)), (x, (y + e).min(100.0))],
                    c.stroke_width(2),
                )))?;
            }
            chart
                .draw_series(LineSeries::new(pts.iter().map(|p| (p.0, p.1)), c.stroke_width(2)))?
                .label(format!("delay {delay}"))
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 24, y)], c.stroke_width(3)));
            chart.draw_series(pts.iter().map(|p| Circle::new((p.0, p.1), 4, c.filled())))?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .label_font(("sans-serif", 15))
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()?;
        Ok(())
    }
}

/// Mean ± std learning curves (fig 5.9, 5.11).
struct Curves {
    title: String,
    /// learner → (episode, mean, std)
    series: BTreeMap<String, Vec<(f64, f64, f64)>>,
    episodes: f64,
}

impl Figure for Curves {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let mut chart = percent_chart(
            root,
            &self.title,
            self.episodes,
            "training episode",
            "goal reach on the test starts [%]",
        )?;
        for (i, (learner, pts)) in self.series.iter().enumerate() {
            let c = colour(i);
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
        legend(&mut chart, SeriesLabelPosition::UpperLeft)?;
        Ok(())
    }
}

/// Episodes to 80 % per seed; seeds that never get there are drawn on a "never" row.
struct ToEighty {
    title: String,
    /// learner → (delay, first episode or None)
    series: BTreeMap<String, Vec<(f64, Option<f64>)>>,
    x_max: f64,
    within: f64,
}

impl Figure for ToEighty {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let never = self.within + 10.0;
        let mut chart = ChartBuilder::on(root)
            .caption(&self.title, ("sans-serif", 20))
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
        chart.draw_series(std::iter::once(PathElement::new(
            vec![(0.0, never), (self.x_max + 1.0, never)],
            BLACK.mix(0.3),
        )))?;
        let n = self.series.len().max(1) as f64;
        for (i, (learner, pts)) in self.series.iter().enumerate() {
            let c = colour(i);
            let dx = (i as f64 - (n - 1.0) / 2.0) * 0.18;
            let shapes: Vec<(f64, f64)> = pts.iter().map(|(d, e)| (d + dx, e.unwrap_or(never))).collect();
            chart
                .draw_series(shapes.iter().map(|p| Circle::new(*p, 4, c.filled())))?
                .label(learner.as_str())
                .legend(move |(x, y)| Circle::new((x + 12, y), 4, c.filled()));
        }
        legend(&mut chart, SeriesLabelPosition::LowerRight)?;
        Ok(())
    }
}

/// Two weight-matrix heatmaps with a shared diverging colour scale (fig 5.3).
struct Matrices {
    title: String,
    /// panel → (size, row-major weights, spectral radius, zero fraction)
    panels: Vec<(String, usize, Vec<f64>, f64, f64)>,
}

fn diverging(v: f64, max: f64) -> RGBColor {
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

/// A recorded test run: its cell and every series over t.
struct TraceData {
    learner: String,
    delay: i64,
    seed: i64,
    series: BTreeMap<String, Vec<f64>>,
}

impl TraceData {
    fn get(&self, name: &str) -> &[f64] {
        self.series.get(name).map_or(&[], Vec::as_slice)
    }

    fn features(&self) -> Vec<&[f64]> {
        let mut k: Vec<(usize, &Vec<f64>)> = self
            .series
            .iter()
            .filter_map(|(n, v)| n.strip_prefix('f')?.parse().ok().map(|i| (i, v)))
            .collect();
        k.sort_by_key(|(i, _)| *i);
        k.into_iter().map(|(_, v)| v.as_slice()).collect()
    }
}

/// The trace of the seed whose final policy did best (ties: the lowest seed).
fn best_trace(table_dir: &Path) -> Result<TraceData> {
    let per_seed = read_table(table_dir, "per_seed")?;
    let (learner, delay, seed, fin) = (
        strings(&per_seed, "learner")?,
        ints(&per_seed, "delay")?,
        ints(&per_seed, "seed")?,
        floats(&per_seed, "final_goal_reach_pct")?,
    );
    let mut best = 0;
    for i in 1..learner.len() {
        if fin[i].unwrap_or(0.0) > fin[best].unwrap_or(0.0) {
            best = i;
        }
    }
    let traces = read_table(table_dir, "traces")?;
    let (tl, td, ts, tt, series, value) = (
        strings(&traces, "learner")?,
        ints(&traces, "delay")?,
        ints(&traces, "seed")?,
        ints(&traces, "t")?,
        strings(&traces, "series")?,
        floats(&traces, "value")?,
    );
    let mut out: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    for i in 0..tl.len() {
        if tl[i] == learner[best] && td[i] == delay[best] && ts[i] == seed[best] {
            let v = out.entry(series[i].clone()).or_default();
            let t = tt[i].unwrap_or(0) as usize;
            if v.len() <= t {
                v.resize(t + 1, f64::NAN);
            }
            v[t] = value[i].unwrap_or(f64::NAN);
        }
    }
    if out.is_empty() {
        return Err(anyhow!(
            "{}: no recorded test run (set trace_start in the experiment)",
            table_dir.display()
        ));
    }
    Ok(TraceData {
        learner: learner[best].clone(),
        delay: delay[best].unwrap_or(0),
        seed: seed[best].unwrap_or(0),
        series: out,
    })
}

fn series_range(values: &[&[f64]], pad: f64) -> (f64, f64) {
    let (lo, hi) = values
        .iter()
        .flat_map(|v| v.iter())
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    if lo.is_finite() {
        (lo - pad, hi + pad)
    } else {
        (-1.0, 1.0)
    }
}

/// Fig 5.1: the hill with its regions and the test run on it, and position over time.
struct Hill {
    title: String,
    trace: TraceData,
}

impl Figure for Hill {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        use esfq::plant::MountainCar;
        let plant = MountainCar::default();
        let root = root.titled(&self.title, ("sans-serif", 19))?;
        let (left, right) = root.split_horizontally(SIZE.0 / 2);
        let s = self.trace.get("s_m");
        let (lo, hi) = (-1.5f64, 1.0f64);
        let mut c = ChartBuilder::on(&left)
            .caption("hill H(s), regions, and the test run", ("sans-serif", 16))
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(56)
            .build_cartesian_2d(lo..hi, -0.4f64..1.0f64)?;
        c.configure_mesh()
            .x_desc("position s [m]")
            .y_desc("height H(s) [m]")
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 15))
            .draw()?;
        c.draw_series(std::iter::once(Rectangle::new(
            [(lo, -0.4), (plant.failure_position, 1.0)],
            RGBColor(213, 94, 0).mix(0.15).filled(),
        )))?
        .label("failure (s < −1.2)")
        .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 16, y + 5)], RGBColor(213, 94, 0).mix(0.3).filled()));
        c.draw_series(std::iter::once(Rectangle::new(
            [(plant.goal_position, -0.4), (hi, 1.0)],
            RGBColor(0, 158, 115).mix(0.15).filled(),
        )))?
        .label("goal (s > 0.7)")
        .legend(|(x, y)| Rectangle::new([(x, y - 5), (x + 16, y + 5)], RGBColor(0, 158, 115).mix(0.3).filled()));
        let steps = 400;
        c.draw_series(LineSeries::new(
            (0..=steps).map(|k| {
                let x = lo + (hi - lo) * k as f64 / steps as f64;
                (x, MountainCar::height(x))
            }),
            BLACK.stroke_width(2),
        ))?
        .label("hill")
        .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], BLACK.stroke_width(2)));
        let n = s.len().max(2) as f64;
        c.draw_series(s.iter().enumerate().filter(|(_, v)| v.is_finite()).map(|(k, &x)| {
            let shade = (230.0 * (1.0 - k as f64 / (n - 1.0))) as u8;
            Circle::new(
                (x.clamp(lo, hi), MountainCar::height(x.clamp(lo, hi))),
                3,
                RGBColor(shade, shade, 255).filled(),
            )
        }))?
        .label("test run (light → dark: time)")
        .legend(|(x, y)| Circle::new((x + 8, y), 4, RGBColor(60, 60, 255).filled()));
        c.configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .label_font(("sans-serif", 13))
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()?;

        let mut r = ChartBuilder::on(&right)
            .caption("position over the test run", ("sans-serif", 16))
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(56)
            .build_cartesian_2d(0f64..n, lo..hi)?;
        r.configure_mesh()
            .x_desc("cycle (0.05 s each)")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_desc("position s [m]")
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 15))
            .draw()?;
        for (y, col) in [
            (plant.failure_position, RGBColor(213, 94, 0)),
            (plant.goal_position, RGBColor(0, 158, 115)),
        ] {
            r.draw_series(std::iter::once(PathElement::new(
                vec![(0.0, y), (n, y)],
                col.stroke_width(2),
            )))?;
        }
        r.draw_series(LineSeries::new(
            s.iter().enumerate().map(|(k, v)| (k as f64, *v)),
            RGBColor(0, 114, 178).stroke_width(2),
        ))?;
        Ok(())
    }
}

/// Fig 5.2: θ and x over the test run with the working and goal regions, and frames.
struct Pendulum {
    title: String,
    trace: TraceData,
}

impl Figure for Pendulum {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        use esfq::plant::CartPole;
        let p = CartPole::default();
        let root = root.titled(&self.title, ("sans-serif", 19))?;
        let (top, bottom) = root.split_vertically(SIZE.1 * 11 / 20);
        let (tl, tr) = top.split_horizontally(SIZE.0 / 2);
        let theta = self.trace.get("theta_rad");
        let x = self.trace.get("x_m");
        let n = theta.len().max(2) as f64;
        for (area, v, limit, goal, name, unit) in [
            (&tl, theta, p.theta_limit, p.goal_theta, "pole angle θ", "rad"),
            (&tr, x, p.x_limit, p.goal_x, "cart position x", "m"),
        ] {
            let mut c = ChartBuilder::on(area)
                .caption(
                    format!("{name}: working |·| ≤ {limit}, goal |·| < {goal}"),
                    ("sans-serif", 15),
                )
                .margin(12)
                .x_label_area_size(40)
                .y_label_area_size(56)
                .build_cartesian_2d(0f64..n, {
                    // Room for the limits and for the last state, which lies beyond them.
                    let top = v
                        .iter()
                        .filter(|y| y.is_finite())
                        .fold(limit * 1.15, |m, y| m.max(y.abs() * 1.05));
                    -top..top
                })?;
            c.configure_mesh()
                .x_desc("cycle (0.05 s each)")
                .x_label_formatter(&|x| format!("{x:.0}"))
                .y_label_formatter(&|y| format!("{:.1}", if y.abs() < 1e-9 { 0.0 } else { *y }))
                .y_desc(format!("{name} [{unit}]"))
                .light_line_style(WHITE.mix(0.0))
                .label_style(("sans-serif", 12))
                .axis_desc_style(("sans-serif", 14))
                .draw()?;
            c.draw_series(std::iter::once(Rectangle::new(
                [(0.0, -goal), (n, goal)],
                RGBColor(0, 158, 115).mix(0.3).filled(),
            )))?;
            for y in [-limit, limit] {
                c.draw_series(std::iter::once(PathElement::new(
                    vec![(0.0, y), (n, y)],
                    RGBColor(213, 94, 0).stroke_width(2),
                )))?;
            }
            c.draw_series(LineSeries::new(
                v.iter().enumerate().map(|(k, v)| (k as f64, *v)),
                RGBColor(0, 114, 178).stroke_width(2),
            ))?;
        }
        // Frames: cart and pole at six moments of the run, each panel centred on the cart.
        let (caption, panels) = bottom.split_vertically(26);
        caption.draw(&Text::new(
            "six frames of the run, each centred on the cart (pole length 2l = 1 m; green: goal |θ| < 0.05 rad)",
            (12, 6),
            ("sans-serif", 14),
        ))?;
        let frames = 6usize;
        let len = theta.len();
        for (k, panel) in panels.split_evenly((1, frames)).iter().enumerate() {
            let i = k * len.saturating_sub(1) / (frames - 1);
            let (th, cx) = (theta.get(i).copied().unwrap_or(0.0), x.get(i).copied().unwrap_or(0.0));
            let mut f = ChartBuilder::on(panel)
                .caption(format!("t = {i}: θ = {th:.2}, x = {cx:.2}"), ("sans-serif", 12))
                .margin(6)
                .build_cartesian_2d(-0.8f64..0.8f64, -0.2f64..1.15f64)?;
            // The goal cone: directions with |θ| < goal_theta.
            let g = p.goal_theta;
            f.draw_series(std::iter::once(Polygon::new(
                vec![
                    (0.0, 0.0),
                    (1.1 * g.sin(), 1.1 * g.cos()),
                    (-1.1 * g.sin(), 1.1 * g.cos()),
                ],
                RGBColor(0, 158, 115).mix(0.35),
            )))?;
            f.draw_series(std::iter::once(PathElement::new(
                vec![(-0.8, -0.02), (0.8, -0.02)],
                BLACK.mix(0.4),
            )))?;
            f.draw_series(std::iter::once(Rectangle::new(
                [(-0.15, -0.1), (0.15, 0.0)],
                RGBColor(60, 60, 60).filled(),
            )))?;
            let tip = (2.0 * p.half_length * th.sin(), 2.0 * p.half_length * th.cos());
            f.draw_series(std::iter::once(PathElement::new(
                vec![(0.0, 0.0), tip],
                RGBColor(0, 114, 178).stroke_width(4),
            )))?;
        }
        Ok(())
    }
}

/// Fig 5.11: reservoir activations over the test run, the plant and the action, and the learning curve.
struct MountainCarRun {
    title: String,
    trace: TraceData,
    curve: Curves,
}

impl Figure for MountainCarRun {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let root = root.titled(&self.title, ("sans-serif", 19))?;
        let (left, right) = root.split_horizontally(SIZE.0 * 3 / 5);
        let rows = left.split_evenly((2, 1));
        let feats = self.trace.features();
        let n = feats.first().map_or(2, |f| f.len()).max(2) as f64;
        let (lo, hi) = series_range(&feats, 0.02);
        let mut a = ChartBuilder::on(&rows[0])
            .caption(
                format!("{} reservoir units over the test run", feats.len()),
                ("sans-serif", 15),
            )
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(0f64..n, lo..hi)?;
        a.configure_mesh()
            .x_desc("cycle")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_desc("activation x_i")
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 14))
            .draw()?;
        for (i, f) in feats.iter().enumerate() {
            a.draw_series(LineSeries::new(
                f.iter().enumerate().map(|(k, v)| (k as f64, *v)),
                colour(i).mix(0.8),
            ))?;
        }
        let (s, v, u) = (
            self.trace.get("s_m"),
            self.trace.get("s_dot_m_s"),
            self.trace.get("applied_force_n"),
        );
        let (lo, hi) = series_range(&[s, v, &u.iter().map(|f| f / 4.0).collect::<Vec<_>>()], 0.1);
        let mut b = ChartBuilder::on(&rows[1])
            .caption("position, velocity and applied force / 4 N", ("sans-serif", 15))
            .margin(10)
            .x_label_area_size(36)
            .y_label_area_size(56)
            .build_cartesian_2d(0f64..n, lo..hi)?;
        b.configure_mesh()
            .x_desc("cycle (0.05 s each)")
            .x_label_formatter(&|x| format!("{x:.0}"))
            .y_desc("s [m], ṡ [m/s], u/4 [N]")
            .light_line_style(WHITE.mix(0.0))
            .label_style(("sans-serif", 12))
            .axis_desc_style(("sans-serif", 14))
            .draw()?;
        for (i, (name, series, scale)) in [
            ("position s", s, 1.0),
            ("velocity ṡ", v, 1.0),
            ("applied force / 4", u, 0.25),
        ]
        .into_iter()
        .enumerate()
        {
            let c = colour(i);
            b.draw_series(LineSeries::new(
                series
                    .iter()
                    .enumerate()
                    .filter(|(_, y)| y.is_finite())
                    .map(|(k, y)| (k as f64, y * scale)),
                c.stroke_width(2),
            ))?
            .label(name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(3)));
        }
        b.configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .label_font(("sans-serif", 12))
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()?;
        self.curve.draw(&right)
    }
}

fn seeds_label(df: &DataFrame) -> Result<String> {
    let s: Vec<i64> = ints(df, "seeds")?.into_iter().flatten().collect();
    let (lo, hi) = (
        s.iter().min().copied().unwrap_or(0),
        s.iter().max().copied().unwrap_or(0),
    );
    Ok(if lo == hi {
        format!("{lo} seeds per point")
    } else {
        format!("{lo}-{hi} seeds per point")
    })
}

fn by_delay(df: &DataFrame, value: &str, err: Option<&str>, title: String, y_desc: &str) -> Result<ByDelay> {
    let (learner, delay, v) = (strings(df, "learner")?, ints(df, "delay")?, floats(df, value)?);
    let e = match err {
        Some(c) => floats(df, c)?,
        None => vec![None; learner.len()],
    };
    let mut series: BTreeMap<String, Vec<(f64, f64, Option<f64>)>> = BTreeMap::new();
    let mut x_max: f64 = 1.0;
    for i in 0..learner.len() {
        let d = delay[i].unwrap_or(0) as f64;
        x_max = x_max.max(d);
        series
            .entry(learner[i].clone())
            .or_default()
            .push((d, v[i].unwrap_or(0.0), e[i]));
    }
    Ok(ByDelay {
        title,
        y_desc: y_desc.into(),
        series,
        x_max,
    })
}

/// The delay fig 5.9 shows: 27 if present, else the largest one run.
pub fn curve_delay(delays: &[i64]) -> Option<i64> {
    if delays.contains(&27) {
        Some(27)
    } else {
        delays.iter().copied().max()
    }
}

fn curves(df: &DataFrame, delay: Option<i64>, title: String) -> Result<Curves> {
    let (learner, d, ep, mean, std) = (
        strings(df, "learner")?,
        ints(df, "delay")?,
        ints(df, "episode")?,
        floats(df, "mean_goal_reach_pct")?,
        floats(df, "std_goal_reach_pct")?,
    );
    let mut series: BTreeMap<String, Vec<(f64, f64, f64)>> = BTreeMap::new();
    let mut episodes: f64 = 1.0;
    for i in 0..learner.len() {
        if delay.is_some() && d[i] != delay {
            continue;
        }
        let e = ep[i].unwrap_or(0) as f64;
        episodes = episodes.max(e);
        series
            .entry(learner[i].clone())
            .or_default()
            .push((e, mean[i].unwrap_or(0.0), std[i].unwrap_or(0.0)));
    }
    Ok(Curves {
        title,
        series,
        episodes,
    })
}

/// Sidecar: the tables a figure was drawn from (with BLAKE3) and the cells behind them.
fn sidecar(stem: &Path, target: &Target, profile: &str, table_dir: &Path, tables: &[&str]) -> Result<PathBuf> {
    let mut used = Vec::new();
    for t in tables {
        let p = table_dir.join(format!("{t}.parquet"));
        let bytes = std::fs::read(&p).with_context(|| format!("reading {}", p.display()))?;
        used.push(serde_json::json!({ "path": p.strip_prefix(crate::repo()).unwrap_or(&p), "blake3": blake3::hash(&bytes).to_hex().to_string() }));
    }
    // Targets without learning runs (fig 5.3, tab 5.1) have no per-seed table.
    let cells: Vec<String> = if table_dir.join("per_seed.parquet").exists() {
        strings(&read_table(table_dir, "per_seed")?, "cell_key")?
    } else {
        Vec::new()
    };
    let json = serde_json::json!({ "figure": target.name, "profile": profile, "tables": used, "cells": cells });
    let path = with_suffix(stem, "json");
    std::fs::write(&path, serde_json::to_string_pretty(&json)?)?;
    Ok(path)
}

/// Whether a target has a drawing function.
pub fn has_figure(name: &str) -> bool {
    matches!(
        name,
        "fig5.1"
            | "fig5.2"
            | "fig5.3"
            | "tab5.1"
            | "fig5.7"
            | "fig5.8"
            | "fig5.9"
            | "fig5.10"
            | "fig5.11"
            | "ridge-pendulum"
            | "large-reservoir"
            | "input-scaling"
    )
}

/// Draw the figure of `target` from the tables in `table_dir` into `out_dir`.
pub fn draw(target: &Target, profile: &str, table_dir: &Path, out_dir: &Path) -> Result<Vec<PathBuf>> {
    let stem = out_dir.join(format!("{}-{profile}", target.name));
    let title = |what: &str, seeds: &str| format!("{} · {what} · profile {profile}, {seeds}", target.name);
    let (files, tables): (Vec<PathBuf>, Vec<&str>) = match target.name {
        "fig5.7" => {
            let df = read_table(table_dir, "max_goal_reach")?;
            let f = by_delay(
                &df,
                "max_over_seeds",
                None,
                title("best run's max goal reach", &seeds_label(&df)?),
                "max over seeds and episodes of goal reach [%]",
            )?;
            (render(&f, &stem)?, vec!["max_goal_reach"])
        }
        "large-reservoir" => {
            let df = read_table(table_dir, "max_goal_reach")?;
            let (delay, size, mean, std) = (
                ints(&df, "delay")?,
                ints(&df, "reservoir_size")?,
                floats(&df, "mean_over_seeds")?,
                floats(&df, "std_over_seeds")?,
            );
            let mut series: BTreeMap<i64, Vec<(f64, f64, f64)>> = BTreeMap::new();
            for i in 0..delay.len() {
                let n = size[i].unwrap_or(0) as f64;
                series.entry(delay[i].unwrap_or(0)).or_default().push((
                    n,
                    mean[i].unwrap_or(0.0),
                    std[i].unwrap_or(0.0),
                ));
            }
            for pts in series.values_mut() {
                pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            }
            let max_size = series.values().flatten().map(|p| p.0).fold(20.0, f64::max);
            let f = BySize {
                title: title("ridge ESFQ: goal reach against reservoir size", &seeds_label(&df)?),
                series,
                max_size,
            };
            (render(&f, &stem)?, vec!["max_goal_reach"])
        }
        "fig5.8" | "ridge-pendulum" | "input-scaling" => {
            let df = read_table(table_dir, "max_goal_reach")?;
            let f = by_delay(
                &df,
                "mean_over_seeds",
                Some("std_over_seeds"),
                title("max goal reach, mean ± std", &seeds_label(&df)?),
                "max over episodes of goal reach [%]",
            )?;
            (render(&f, &stem)?, vec!["max_goal_reach"])
        }
        "fig5.1" | "fig5.2" => {
            let trace = best_trace(table_dir)?;
            let title = format!(
                "{} · {} d = {}, seed {}: final policy's test run · profile {profile}",
                target.name, trace.learner, trace.delay, trace.seed
            );
            let files = if target.name == "fig5.1" {
                render(&Hill { title, trace }, &stem)?
            } else {
                render(&Pendulum { title, trace }, &stem)?
            };
            (files, vec!["per_seed", "traces"])
        }
        "fig5.11" => {
            let df = read_table(table_dir, "learning_curves")?;
            let delays: Vec<i64> = ints(&df, "delay")?.into_iter().flatten().collect();
            let d = curve_delay(&delays);
            let curve = curves(&df, d, format!("learning curve, {}", seeds_label(&df)?))?;
            let trace = best_trace(table_dir)?;
            let title = format!(
                "{} · ridge ESFQ, mountain car, d = {}: seed {}'s final test run · profile {profile}",
                target.name, trace.delay, trace.seed
            );
            (
                render(&MountainCarRun { title, trace, curve }, &stem)?,
                vec!["learning_curves", "per_seed", "traces"],
            )
        }
        "fig5.9" => {
            let df = read_table(table_dir, "learning_curves")?;
            let delays: Vec<i64> = ints(&df, "delay")?.into_iter().flatten().collect();
            let d = curve_delay(&delays);
            let label = format!("learning curves at d = {}", d.map_or("?".into(), |d| d.to_string()));
            let curves = curves(&df, d, title(&label, &seeds_label(&df)?))?;
            let (learner, delay, ep, size) = (
                strings(&df, "learner")?,
                ints(&df, "delay")?,
                ints(&df, "episode")?,
                floats(&df, "mean_batch_size")?,
            );
            let mut batch: BTreeMap<String, Vec<(f64, f64)>> = BTreeMap::new();
            for i in 0..learner.len() {
                if d.is_some() && delay[i] == d {
                    batch
                        .entry(learner[i].clone())
                        .or_default()
                        .push((ep[i].unwrap_or(0) as f64, size[i].unwrap_or(0.0)));
                }
            }
            (
                render(&CurvesWithBatch { curves, batch }, &stem)?,
                vec!["learning_curves"],
            )
        }
        "fig5.10" => {
            let df = read_table(table_dir, "per_seed")?;
            let (learner, delay, first) = (
                strings(&df, "learner")?,
                ints(&df, "delay")?,
                floats(&df, "first_episode_80")?,
            );
            let mut series: BTreeMap<String, Vec<(f64, Option<f64>)>> = BTreeMap::new();
            let mut x_max: f64 = 1.0;
            for i in 0..learner.len() {
                let d = delay[i].unwrap_or(0) as f64;
                x_max = x_max.max(d);
                series.entry(learner[i].clone()).or_default().push((d, first[i]));
            }
            let seeds = read_table(table_dir, "episodes_to_80")?;
            let f = ToEighty {
                title: title("episodes to 80 % goal reach (each dot a seed)", &seeds_label(&seeds)?),
                series,
                x_max,
                within: crate::aggregate::EPISODES_TO_80_WITHIN as f64,
            };
            (render(&f, &stem)?, vec!["per_seed", "episodes_to_80"])
        }
        "fig5.3" => {
            let long = read_table(table_dir, "matrices")?;
            let spectra = read_table(table_dir, "matrix_spectra")?;
            let (panel, row, col, w) = (
                strings(&long, "panel")?,
                ints(&long, "row")?,
                ints(&long, "col")?,
                floats(&long, "weight")?,
            );
            let mut panels = Vec::new();
            let (names, sizes, rhos, zeros) = (
                strings(&spectra, "panel")?,
                ints(&spectra, "size")?,
                floats(&spectra, "spectral_radius")?,
                floats(&spectra, "zero_fraction")?,
            );
            for k in 0..names.len() {
                let n = sizes[k].unwrap_or(0) as usize;
                let mut m = vec![0.0; n * n];
                for i in 0..panel.len() {
                    if panel[i] == names[k] {
                        m[row[i].unwrap_or(0) as usize * n + col[i].unwrap_or(0) as usize] = w[i].unwrap_or(0.0);
                    }
                }
                panels.push((names[k].clone(), n, m, rhos[k].unwrap_or(0.0), zeros[k].unwrap_or(0.0)));
            }
            let f = Matrices {
                title: format!("{} · reservoir weight matrices W, 20 units (no learning)", target.name),
                panels,
            };
            (render(&f, &stem)?, vec!["matrices", "matrix_spectra"])
        }
        "tab5.1" => {
            let df = read_table(table_dir, "search_space")?;
            let (name, values, optimized, when, key) = (
                strings(&df, "parameter")?,
                strings(&df, "values")?,
                df.column("optimized")?
                    .bool()?
                    .iter()
                    .map(|b| b.unwrap_or(false))
                    .collect::<Vec<_>>(),
                strings(&df, "only_with_readout")?,
                strings(&df, "config_key")?,
            );
            let mut md = format!(
                "<!-- generated by `cargo xtask reproduce tab5.1` from experiments/hpo.toml; do not edit -->\n\n\
                 Table 5.1 (profile {profile}): the searched echo state parameters.\n\n\
                 | parameter | values | searched | config key |\n|---|---|---|---|\n"
            );
            for i in 0..name.len() {
                let cond = if when[i].is_empty() {
                    String::new()
                } else {
                    format!(" (only with a {} readout)", when[i])
                };
                md.push_str(&format!(
                    "| {} | {}{cond} | {} | `{}` |\n",
                    name[i],
                    values[i],
                    if optimized[i] { "yes" } else { "no" },
                    key[i]
                ));
            }
            std::fs::create_dir_all(out_dir)?;
            let path = with_suffix(&stem, "md");
            std::fs::write(&path, md)?;
            (vec![path], vec!["search_space"])
        }
        other => return Err(anyhow!("no drawing function for {other} yet")),
    };
    let mut all = files;
    all.push(sidecar(&stem, target, profile, table_dir, &tables)?);
    Ok(all)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::targets::TARGETS;

    fn png_size(path: &Path) -> (u32, u32) {
        let b = std::fs::read(path).unwrap();
        assert_eq!(&b[1..4], b"PNG");
        let be = |i: usize| u32::from_be_bytes(b[i..i + 4].try_into().unwrap());
        (be(16), be(20))
    }

    /// Small hand-made tables in the aggregated layout.
    fn tables(dir: &Path) {
        use crate::aggregate::write;
        let learners = || ["esfq", "esfq", "nfq", "nfq"].map(String::from).to_vec();
        let mut max = df!(
            "experiment" => vec!["e".to_string(); 4], "learner" => learners(), "delay" => [1i64, 27, 1, 27],
            "seeds" => [2u32, 2, 2, 2], "max_over_seeds" => [90.0, 40.0, 70.0, 10.0],
            "mean_over_seeds" => [80.0, 30.0, 60.0, 5.0], "std_over_seeds" => [5.0, 10.0, 3.0, 1.0],
            "min_over_seeds" => [70.0, 20.0, 57.0, 4.0], "reservoir_size" => [20i64, 20, 100, 100],
        )
        .unwrap();
        write(dir, "max_goal_reach", &mut max).unwrap();
        let mut curves = df!(
            "experiment" => vec!["e".to_string(); 4], "learner" => learners(), "delay" => [27i64, 27, 27, 27],
            "episode" => [1i64, 2, 1, 2], "seeds" => [2u32, 2, 2, 2], "mean_goal_reach_pct" => [10.0, 30.0, 5.0, 8.0],
            "std_goal_reach_pct" => [2.0, 4.0, 1.0, 1.0], "mean_batch_size" => [10.0, 20.0, 10.0, 20.0],
        )
        .unwrap();
        write(dir, "learning_curves", &mut curves).unwrap();
        let mut per_seed = df!(
            "experiment" => vec!["e".to_string(); 4], "learner" => learners(), "delay" => [1i64, 27, 1, 27],
            "seed" => [0i64, 0, 0, 0], "max_goal_reach_pct" => [90.0, 40.0, 85.0, 10.0],
            "final_goal_reach_pct" => [88.0, 30.0, 80.0, 5.0],
            "first_episode_80" => [Some(12i64), None, Some(40), None], "cell_key" => ["a", "b", "c", "d"].map(String::from).to_vec(),
        )
        .unwrap();
        write(dir, "per_seed", &mut per_seed).unwrap();
        // One recorded run (esfq, d = 1, seed 0) with the series of both plants.
        let names = ["s_m", "s_dot_m_s", "theta_rad", "x_m", "applied_force_n", "f0", "f1"];
        let (mut t, mut series, mut value) = (vec![], vec![], vec![]);
        for k in 0..30i64 {
            for (j, n) in names.iter().enumerate() {
                t.push(k);
                series.push(n.to_string());
                value.push(((k as f64) * 0.1 + j as f64).sin() * 0.4);
            }
        }
        let rows = t.len();
        let mut traces = df!(
            "experiment" => vec!["e".to_string(); rows], "learner" => vec!["esfq".to_string(); rows],
            "delay" => vec![1i64; rows], "seed" => vec![0i64; rows], "t" => t, "series" => series, "value" => value,
        )
        .unwrap();
        write(dir, "traces", &mut traces).unwrap();
        let mut space = df!(
            "parameter" => ["spectral radius"].map(String::from).to_vec(), "values" => ["[0, 1]"].map(String::from).to_vec(),
            "kind" => ["real"].map(String::from).to_vec(), "optimized" => [true],
            "only_with_readout" => [""].map(String::from).to_vec(),
            "config_key" => ["memory.spectral_radius"].map(String::from).to_vec(),
            "description" => ["memory"].map(String::from).to_vec(),
        )
        .unwrap();
        write(dir, "search_space", &mut space).unwrap();
        let mut to80 = df!(
            "experiment" => vec!["e".to_string(); 4], "learner" => learners(), "delay" => [1i64, 27, 1, 27],
            "seeds" => [1u32, 1, 1, 1], "seeds_reached" => [1u32, 0, 1, 0],
        )
        .unwrap();
        write(dir, "episodes_to_80", &mut to80).unwrap();
        let decl = crate::experiment::MatrixDecl {
            name: "normal".into(),
            seed: 0,
            reservoir: esfq::esn::ReservoirParams {
                size: 5,
                ..Default::default()
            },
        };
        let (mut long, mut spectra) = crate::aggregate::matrices(&[decl]).unwrap();
        write(dir, "matrices", &mut long).unwrap();
        write(dir, "matrix_spectra", &mut spectra).unwrap();
    }

    #[test]
    fn every_listed_figure_draws_from_small_tables_at_the_declared_size() {
        let dir = std::env::temp_dir().join(format!("xtask-fig-{}", std::process::id()));
        let (tdir, fdir) = (dir.join("tables"), dir.join("figures"));
        tables(&tdir);
        for t in TARGETS.iter().filter(|t| has_figure(t.name)) {
            let files = draw(t, "test", &tdir, &fdir).unwrap_or_else(|e| panic!("{}: {e:#}", t.name));
            if t.name == "tab5.1" {
                let md = std::fs::read_to_string(&files[0]).unwrap();
                assert!(
                    md.contains("| spectral radius | [0, 1] | yes | `memory.spectral_radius` |"),
                    "{md}"
                );
                continue;
            }
            assert_eq!(png_size(&files[0]), SIZE, "{}", t.name);
            let svg = std::fs::read_to_string(&files[1]).unwrap();
            assert!(svg.contains("<svg") && svg.len() > 1000, "{}", t.name);
            let side: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&files[2]).unwrap()).unwrap();
            assert_eq!(side["figure"], t.name);
            assert!(!side["tables"].as_array().unwrap().is_empty());
        }
    }

    #[test]
    fn fig5_9_shows_delay_27_or_else_the_largest() {
        assert_eq!(curve_delay(&[1, 27, 30]), Some(27));
        assert_eq!(curve_delay(&[1, 10]), Some(10));
        assert_eq!(curve_delay(&[]), None);
    }
}
