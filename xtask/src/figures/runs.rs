//! Recorded test runs of a learned policy (fig 5.1, 5.2, 5.11).

use super::charts::Curves;
use super::*;

/// A recorded test run: its cell and every series over t.
pub(super) struct TraceData {
    pub(super) learner: String,
    pub(super) delay: i64,
    pub(super) seed: i64,
    pub(super) series: BTreeMap<String, Vec<f64>>,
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
pub(super) fn best_trace(table_dir: &Path) -> Result<TraceData> {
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

pub(super) fn series_range(values: &[&[f64]], pad: f64) -> (f64, f64) {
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
pub(super) struct Hill {
    pub(super) title: String,
    pub(super) trace: TraceData,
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
pub(super) struct Pendulum {
    pub(super) title: String,
    pub(super) trace: TraceData,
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
pub(super) struct MountainCarRun {
    pub(super) title: String,
    pub(super) trace: TraceData,
    pub(super) curve: Curves,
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
