//! How a learner's line looks beyond its colour (issue 40): nine learners on one
//! chart cannot be told apart by colour alone, so each has a marker too, and the two
//! families differ in their stroke. The thesis' learners (its ESFQ variants and
//! delay-line NFQ) are drawn solid with filled markers; ours (the extensions, and the
//! NFQ baselines the thesis does not run) dashed with hollow ones. A series that is no
//! known learner (a delay, a search) keeps a solid line and a filled circle.

use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;
use plotters_backend::{BackendCoord, DrawingErrorKind};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Marker {
    Circle,
    Square,
    Triangle,
    Diamond,
    Cross,
}

/// A series' stroke and marker.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) struct Look {
    /// Dashed: one of our learners; solid: the thesis' (or no learner).
    pub(super) dashed: bool,
    pub(super) marker: Marker,
    /// Filled markers for the thesis' family, hollow for ours.
    pub(super) filled: bool,
}

/// The look of the series labelled `label` (a learner's name, or anything else).
pub(super) fn look(label: &str) -> Look {
    use Marker::*;
    let (ours, marker) = match label {
        "esfq" => (false, Circle),
        "esfq-searched" => (false, Square),
        "esfq-washout-1" => (false, Triangle),
        "nfq-delay-line" => (false, Diamond),
        "esfq-action-feedback" => (true, Circle),
        "esfq-extended" => (true, Square),
        "esfq-extended-action-feedback" => (true, Triangle),
        "nfq-augmented" => (true, Diamond),
        "nfq-memoryless" => (true, Cross),
        // A user's learner (a name without spaces): a marker of its own, from its
        // name, so that two new learners are told apart beyond their colours. Other
        // series (a delay, a search) keep the filled circle.
        other if !other.contains(' ') && !other.is_empty() => {
            let h = other
                .bytes()
                .fold(0u32, |h, b| h.wrapping_mul(31).wrapping_add(u32::from(b)));
            (false, [Circle, Square, Triangle, Diamond, Cross][(h % 5) as usize])
        }
        _ => (false, Circle),
    };
    Look {
        dashed: ours,
        marker,
        filled: !ours,
    }
}

/// A marker of `look` at `at` (chart or pixel coordinates), 4–5 px across; with
/// `line`, the legend's glyph: a 24 px stroke as the series draws it, the marker in
/// its middle. One element type for every look, so that a legend closure can return it.
pub(super) struct Mark<C> {
    pub(super) at: C,
    pub(super) look: Look,
    pub(super) colour: RGBColor,
    pub(super) line: bool,
}

impl<'b, C: 'b> PointCollection<'b, C> for &'b Mark<C> {
    type Point = &'b C;
    type IntoIter = std::iter::Once<&'b C>;
    fn point_iter(self) -> Self::IntoIter {
        std::iter::once(&self.at)
    }
}

impl<C, DB: DrawingBackend> Drawable<DB> for Mark<C> {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        mut pos: I,
        backend: &mut DB,
        _: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        let Some((x, y)) = pos.next() else {
            return Ok(());
        };
        let stroke = self.colour.stroke_width(2);
        let fill = self.colour.filled();
        if self.line {
            if self.look.dashed {
                for s in (-12..12).step_by(8) {
                    backend.draw_line((x + s, y), (x + (s + 5).min(12), y), &stroke)?;
                }
            } else {
                backend.draw_line((x - 12, y), (x + 12, y), &stroke)?;
            }
        }
        let filled = self.look.filled;
        let shape = |pts: &[(i32, i32)]| -> Vec<BackendCoord> { pts.iter().map(|(dx, dy)| (x + dx, y + dy)).collect() };
        match self.look.marker {
            Marker::Circle => backend.draw_circle((x, y), 4, if filled { &fill } else { &stroke }, filled),
            Marker::Square => backend.draw_rect(
                (x - 4, y - 4),
                (x + 4, y + 4),
                if filled { &fill } else { &stroke },
                filled,
            ),
            Marker::Triangle | Marker::Diamond => {
                let pts: &[(i32, i32)] = if self.look.marker == Marker::Triangle {
                    &[(0, -5), (5, 4), (-5, 4)]
                } else {
                    &[(0, -5), (5, 0), (0, 5), (-5, 0)]
                };
                if filled {
                    backend.fill_polygon(shape(pts), &fill)
                } else {
                    let mut closed = shape(pts);
                    closed.push(closed[0]);
                    backend.draw_path(closed, &stroke)
                }
            }
            Marker::Cross => {
                backend.draw_line((x - 4, y - 4), (x + 4, y + 4), &stroke)?;
                backend.draw_line((x - 4, y + 4), (x + 4, y - 4), &stroke)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_two_families_differ_in_stroke_and_every_learner_in_marker_or_fill() {
        let thesis = ["esfq", "esfq-searched", "esfq-washout-1", "nfq-delay-line"];
        let ours = [
            "esfq-action-feedback",
            "esfq-extended",
            "esfq-extended-action-feedback",
            "nfq-augmented",
            "nfq-memoryless",
        ];
        assert!(thesis.iter().all(|l| !look(l).dashed && look(l).filled));
        assert!(ours.iter().all(|l| look(l).dashed && !look(l).filled));
        let all: Vec<Look> = thesis.iter().chain(&ours).map(|l| look(l)).collect();
        for (i, a) in all.iter().enumerate() {
            for b in &all[i + 1..] {
                assert_ne!(a, b);
            }
        }
        assert_eq!(look("delay 27"), look("esfq"));
    }

    #[test]
    fn a_users_learners_get_markers_of_their_own() {
        // Two learners of a new experiment (`experiments/my-study.toml`, README).
        let (a, b) = (look("my-esfq"), look("my-nfq"));
        assert!(!a.dashed && a.filled);
        assert_ne!(a.marker, b.marker, "{a:?} {b:?}");
        assert_eq!(look("my-esfq"), a, "the same name, the same look");
    }
}
