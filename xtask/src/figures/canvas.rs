//! The drawing helpers every figure shares: the canvas (size, bundled font, PNG and
//! SVG output), the palette and the learners' fixed colours, the percentage chart,
//! lines with error bars and the legend that hides the least. They know plotters, not
//! the result tables or any target.

use std::path::{Path, PathBuf};
use std::sync::Once;

use anyhow::{Context, Result};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// Pixel size of every figure.
pub const SIZE: (u32, u32) = (1000, 640);

pub(super) static FONT: Once = Once::new();

pub(super) fn register_font() {
    FONT.call_once(|| {
        plotters::style::register_font(
            "sans-serif",
            FontStyle::Normal,
            include_bytes!("../../assets/DejaVuSans.ttf"),
        )
        .map_err(|_| ())
        .expect("the bundled font parses");
    });
}

/// Okabe–Ito colours (distinguishable with colour blindness), then grey.
pub(super) const PALETTE: [RGBColor; 9] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(117, 60, 160),
    RGBColor(240, 228, 66),
    RGBColor(120, 120, 120),
];

/// The i-th colour of the palette (series that are not learners: delays, searches).
pub(super) fn colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// Learners that keep one colour in every figure, whatever else is drawn beside them.
pub(super) const LEARNER_COLOURS: [(&str, usize); 7] = [
    ("esfq", 0),
    ("esfq-searched", 1),
    ("esfq-washout-1", 2),
    ("esfq-action-feedback", 3),
    ("nfq-delay-line", 4),
    ("nfq-memoryless", 5),
    ("nfq-augmented", 6),
];

/// Colours for the learners of one figure, in order: the main learners their fixed
/// colour, every other one the next colour no learner of this figure uses.
pub(super) fn learner_colours<S: AsRef<str>>(names: &[S]) -> Vec<RGBColor> {
    let fixed = |n: &str| LEARNER_COLOURS.iter().find(|(l, _)| *l == n).map(|p| p.1);
    let mut used: Vec<usize> = names.iter().filter_map(|n| fixed(n.as_ref())).collect();
    names
        .iter()
        .map(|n| {
            let i = fixed(n.as_ref()).unwrap_or_else(|| {
                let free = (0..PALETTE.len()).find(|i| !used.contains(i)).unwrap_or(used.len());
                used.push(free);
                free
            });
            colour(i)
        })
        .collect()
}

/// Something that draws itself on any backend.
pub(super) trait Figure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static;
}

/// `stem` + `.ext` (`with_extension` would eat the `.7` of `fig5.7`).
pub(super) fn with_suffix(stem: &Path, ext: &str) -> PathBuf {
    let mut s = stem.as_os_str().to_owned();
    s.push(".");
    s.push(ext);
    PathBuf::from(s)
}

pub(super) fn render(fig: &impl Figure, stem: &Path) -> Result<Vec<PathBuf>> {
    render_sized(fig, stem, SIZE)
}

/// As [`render`], at `size` pixels (a figure of stacked panels is taller).
pub(super) fn render_sized(fig: &impl Figure, stem: &Path, size: (u32, u32)) -> Result<Vec<PathBuf>> {
    register_font();
    if let Some(dir) = stem.parent() {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    let png = with_suffix(stem, "png");
    let svg = with_suffix(stem, "svg");
    {
        let root = BitMapBackend::new(&png, size).into_drawing_area();
        root.fill(&WHITE)?;
        fig.draw(&root)?;
        root.present()?;
    }
    {
        let root = SVGBackend::new(&svg, size).into_drawing_area();
        root.fill(&WHITE)?;
        fig.draw(&root)?;
        root.present()?;
    }
    Ok(vec![png, svg])
}

/// The caption font: 20 px, or smaller (down to 11 px) where a long title would run
/// past the figure's edges at 20 px.
pub(super) fn caption_font<DB: DrawingBackend>(root: &DrawingArea<DB, Shift>, title: &str) -> (&'static str, u32) {
    let room = root.dim_in_pixel().0.saturating_sub(2 * 16) as f64;
    let mut size = 20;
    while size > 11 {
        match root.estimate_text_size(title, &("sans-serif", size).into_text_style(root)) {
            Ok((w, _)) if (w as f64) > room => size -= 1,
            _ => break,
        }
    }
    ("sans-serif", size)
}

/// A chart over x ∈ [0, x_max + 1] and a percentage y ∈ [0, y_max], with the figures'
/// common fonts, integer tick labels and no minor grid.
pub(super) fn percent_chart<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    title: &str,
    (x_max, y_max): (f64, f64),
    x_desc: &str,
    y_desc: &str,
) -> Result<ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>>
where
    DB::ErrorType: 'static,
{
    let mut chart = ChartBuilder::on(root)
        .caption(title, caption_font(root, title))
        .margin(16)
        .x_label_area_size(48)
        .y_label_area_size(64)
        .build_cartesian_2d(0f64..x_max + 1.0, 0f64..y_max)?;
    // Plotters' 10 x labels of three digits (episodes) run into each other in a
    // panel a third of a figure wide.
    let x_labels = if root.dim_in_pixel().0 < 500 && x_max > 50.0 {
        5
    } else {
        10
    };
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc(y_desc)
        .x_labels(x_labels)
        // Delays and episodes are whole numbers: no tick between two of them.
        .x_label_formatter(&|x| {
            if (x - x.round()).abs() < 1e-6 {
                format!("{x:.0}")
            } else {
                String::new()
            }
        })
        .y_label_formatter(&|y| {
            if y_max < 20.0 {
                format!("{y:.1}")
            } else {
                format!("{y:.0}")
            }
        })
        .light_line_style(WHITE.mix(0.0))
        .label_style(("sans-serif", 15))
        .axis_desc_style(("sans-serif", 17))
        .draw()?;
    Ok(chart)
}

/// A point (x, y) with an optional bar from low to high.
pub(super) type BarPoint = (f64, f64, Option<(f64, f64)>);

/// One learner's (or delay's) points: a line, markers, and a bar from low to high where
/// given, clipped to [0, 100] %. The line's stroke and marker follow the label
/// ([`super::looks`]): colour alone does not tell nine learners apart.
pub(super) fn line_with_error_bars<'a, DB: DrawingBackend + 'a, X: Ranged<ValueType = f64>>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, RangedCoordf64>>,
    points: &[BarPoint],
    label: &str,
    c: RGBColor,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    use super::looks::{Mark, look};
    for &(x, _, e) in points {
        if let Some((lo, hi)) = e {
            chart.draw_series(std::iter::once(PathElement::new(
                vec![(x, lo.max(0.0)), (x, hi.min(100.0))],
                c.stroke_width(2),
            )))?;
        }
    }
    let l = look(label);
    let line = points.iter().map(|p| (p.0, p.1));
    let drawn = if l.dashed {
        chart.draw_series(DashedLineSeries::new(line, 8, 5, c.stroke_width(2)))?
    } else {
        chart.draw_series(LineSeries::new(line, c.stroke_width(2)))?
    };
    drawn.label(label).legend(move |(x, y)| Mark {
        at: (x + 12, y),
        look: l,
        colour: c,
        line: true,
    });
    chart.draw_series(points.iter().map(|p| Mark {
        at: (p.0, p.1),
        look: l,
        colour: c,
        line: false,
    }))?;
    Ok(())
}

/// The legend position that hides the least of what a chart draws. Each candidate box,
/// sized from the labels (about 6.5 px per character of the 15 px font, 21 px per row),
/// is scored by how many points sampled along the drawn polylines fall inside it;
/// ties keep the earlier candidate, so a chart whose upper right is free keeps its
/// legend there. `lines` are in data coordinates of the ranges `x` and `y`; `pixels`
/// is the plotting area's size.
pub(super) fn clearest_legend_position(
    lines: &[Vec<(f64, f64)>],
    x: (f64, f64),
    y: (f64, f64),
    pixels: (f64, f64),
    labels: &[&str],
) -> SeriesLabelPosition {
    use SeriesLabelPosition::*;
    let chars = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0) as f64;
    let (w, h) = (
        ((chars * 6.5 + 50.0) / pixels.0).min(1.0),
        ((labels.len() as f64 * 21.0 + 10.0) / pixels.1).min(1.0),
    );
    let (mx, my) = (10.0 / pixels.0, 10.0 / pixels.1);
    let (left, centre, right) = (mx, 0.5 - w / 2.0, 1.0 - mx - w);
    let (top, middle, bottom) = (1.0 - my - h, 0.5 - h / 2.0, my);
    let candidates = [
        (UpperRight, right, top),
        (UpperMiddle, centre, top),
        (UpperLeft, left, top),
        (MiddleRight, right, middle),
        (MiddleMiddle, centre, middle),
        (MiddleLeft, left, middle),
        (LowerRight, right, bottom),
        (LowerMiddle, centre, bottom),
        (LowerLeft, left, bottom),
    ];
    // Sample every segment in the plot's unit square.
    let unit = |(a, b): (f64, f64)| ((a - x.0) / (x.1 - x.0), (b - y.0) / (y.1 - y.0));
    let mut samples = Vec::new();
    for line in lines {
        for pair in line.windows(2) {
            let (p, q) = (unit(pair[0]), unit(pair[1]));
            samples.extend((0..=32).map(|k| {
                let t = k as f64 / 32.0;
                (p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1))
            }));
        }
        if line.len() == 1 {
            samples.push(unit(line[0]));
        }
    }
    let covered = |x0: f64, y0: f64| {
        samples
            .iter()
            .filter(|(a, b)| (x0..=x0 + w).contains(a) && (y0..=y0 + h).contains(b))
            .count()
    };
    let mut best = (usize::MAX, UpperRight);
    for (pos, x0, y0) in candidates {
        let n = covered(x0, y0);
        if n < best.0 {
            best = (n, pos);
        }
    }
    // Where every named place hides something, a finer grid of places (in pixels from
    // the plotting area's upper left) may hide less: a box between a ceiling along the
    // top and the learners' bars, say.
    const STEPS: i32 = 10;
    for i in 0..=STEPS {
        for j in 0..=STEPS {
            if best.0 == 0 {
                break;
            }
            let x0 = mx + f64::from(i) * (1.0 - 2.0 * mx - w).max(0.0) / f64::from(STEPS);
            let y0 = my + f64::from(j) * (1.0 - 2.0 * my - h).max(0.0) / f64::from(STEPS);
            let n = covered(x0, y0);
            if n < best.0 {
                let (px, py) = (x0 * pixels.0, (1.0 - y0 - h) * pixels.1);
                best = (n, Coordinate(px.round() as i32, py.round() as i32));
            }
        }
    }
    best.1
}

/// The legend box every figure uses.
pub(super) fn legend<'a, DB: DrawingBackend + 'a, X: Ranged, Y: Ranged>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<X, Y>>,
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

#[cfg(test)]
mod legend_tests {
    use super::*;

    fn name(p: SeriesLabelPosition) -> &'static str {
        match p {
            SeriesLabelPosition::UpperRight => "upper right",
            SeriesLabelPosition::UpperMiddle => "upper middle",
            SeriesLabelPosition::UpperLeft => "upper left",
            SeriesLabelPosition::MiddleRight => "middle right",
            SeriesLabelPosition::MiddleMiddle => "middle middle",
            SeriesLabelPosition::LowerRight => "lower right",
            _ => "other",
        }
    }

    #[test]
    fn the_legend_avoids_what_it_would_hide() {
        let labels = ["a label of twenty-five c", "b", "c"];
        let at = |lines: &[Vec<(f64, f64)>]| {
            name(clearest_legend_position(
                lines,
                (0.0, 31.0),
                (0.0, 105.0),
                (900.0, 520.0),
                &labels,
            ))
        };
        // A curve falling from the upper left leaves the upper right free: kept there.
        assert_eq!(at(&[vec![(1.0, 100.0), (5.0, 50.0), (30.0, 0.0)]]), "upper right");
        // A ceiling along the top that drops at the right end (fig 5.7 on near-upright
        // starts) above learners near the bottom: only the middle is free.
        let mut ceiling: Vec<(f64, f64)> = (1..=27).map(|d| (d as f64, 100.0)).collect();
        ceiling.extend([(28.0, 87.0), (29.0, 70.0), (30.0, 58.0)]);
        let learner: Vec<(f64, f64)> = (1..=30).map(|d| (d as f64, 10.0)).collect();
        assert_eq!(at(&[ceiling, learner]), "middle middle");
        // Lines across the top and the middle: the lower row is free, its right first.
        let across = |y: f64| vec![(0.0, y), (31.0, y)];
        assert_eq!(at(&[across(100.0), across(52.0)]), "lower right");
        // Nothing drawn: the default.
        assert_eq!(at(&[]), "upper right");
        // A ceiling along the top, learners along the bottom and a tall bar through
        // the middle of every named place's box (narrow-starts): a place off the named
        // ones, clear of all of them.
        let top = across(100.0);
        let bottom = across(10.0);
        let bars: Vec<Vec<(f64, f64)>> = [1.0, 15.5, 30.0].iter().map(|&x| vec![(x, 0.0), (x, 95.0)]).collect();
        let mut all = vec![top.clone(), bottom.clone()];
        all.extend(bars.iter().cloned());
        let place = clearest_legend_position(&all, (0.0, 31.0), (0.0, 105.0), (900.0, 520.0), &labels);
        let SeriesLabelPosition::Coordinate(px, py) = place else {
            panic!("expected a place off the named ones, got {}", name(place));
        };
        // Back in data units, the box is clear of everything drawn.
        let (x0, x1) = (px as f64 / 900.0 * 31.0, (px as f64 + 24.0 * 6.5 + 50.0) / 900.0 * 31.0);
        let (y1, y0) = (
            105.0 * (1.0 - py as f64 / 520.0),
            105.0 * (1.0 - (py as f64 + 3.0 * 21.0 + 10.0) / 520.0),
        );
        assert!(y0 > 10.0 && y1 < 100.0, "{y0}..{y1}");
        assert!(bars.iter().all(|b| b[0].0 < x0 || b[0].0 > x1), "{x0}..{x1}");
    }
}

#[cfg(test)]
mod colour_tests {
    use super::*;

    #[test]
    fn main_learners_keep_their_colour_and_others_take_free_ones() {
        let a = learner_colours(&["esfq", "nfq-delay-line"]);
        let b = learner_colours(&["esfq-searched", "esfq", "ridge-n20", "nfq-delay-line", "ridge-n100"]);
        assert_eq!((a[0], a[1]), (b[1], b[3]));
        let all: Vec<RGBColor> = b.clone();
        for (i, c) in all.iter().enumerate() {
            assert!(!all[..i].contains(c), "two learners of one figure share a colour");
        }
    }
}

#[cfg(test)]
mod caption_tests {
    use super::*;

    #[test]
    fn a_title_too_long_for_the_canvas_is_set_smaller_and_then_fits() {
        register_font();
        let mut buffer = vec![0u8; (SIZE.0 * SIZE.1 * 3) as usize];
        let root = BitMapBackend::with_buffer(&mut buffer, SIZE).into_drawing_area();
        assert_eq!(caption_font(&root, "fig 5.7 · profile full").1, 20);
        let long = "large-reservoir · ridge ESFQ (β chosen per size from a grid): goal reach against reservoir size · profile full, 10 seeds per point";
        let (family, size) = caption_font(&root, long);
        assert!(size < 20, "{size}");
        let (w, _) = root
            .estimate_text_size(long, &(family, size).into_text_style(&root))
            .unwrap();
        assert!(w <= SIZE.0 - 32, "{w} px at {size} px");
    }
}
