//! Resilient propagation (Riedmiller & Braun 1993; thesis §3.3.3): every weight has
//! its own step size Δ, grown by η+ while the gradient keeps its sign and shrunk by
//! η− when it flips. Only the sign of the gradient is used, which is why full-batch
//! NFQ needs no learning rate.

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// Which Rprop.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub enum RpropVariant {
    /// iRprop− (Igel & Hüsken 2000): on a sign flip shrink Δ, make no step and forget
    /// the gradient. CLSquare's choice.
    #[default]
    #[serde(rename = "irprop-")]
    IRpropMinus,
    /// Rprop+ (the original with weight backtracking): on a sign flip undo the last step.
    #[serde(rename = "rprop+")]
    RpropPlus,
}

/// Rprop constants; defaults are CLSquare's.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RpropParams {
    /// Variant. Default iRprop−.
    pub variant: RpropVariant,
    /// Growth factor η+ > 1. Default 1.2.
    pub eta_plus: f64,
    /// Shrink factor η− in (0, 1). Default 0.5.
    pub eta_minus: f64,
    /// Initial step Δ0. Default 0.1.
    pub delta_init: f64,
    /// Smallest step Δmin. Default 1e−6.
    pub delta_min: f64,
    /// Largest step Δmax. Default 50.
    pub delta_max: f64,
}

impl Default for RpropParams {
    fn default() -> Self {
        RpropParams {
            variant: RpropVariant::IRpropMinus,
            eta_plus: 1.2,
            eta_minus: 0.5,
            delta_init: 0.1,
            delta_min: 1e-6,
            delta_max: 50.0,
        }
    }
}

impl RpropParams {
    pub(crate) fn validate(&self) -> Result<()> {
        if !(self.eta_plus > 1.0 && self.eta_plus.is_finite()) {
            return Err(Error::invalid(
                "readout.rprop.eta_plus",
                self.eta_plus,
                "a finite number > 1",
            ));
        }
        if !(self.eta_minus > 0.0 && self.eta_minus < 1.0) {
            return Err(Error::invalid("readout.rprop.eta_minus", self.eta_minus, "(0, 1)"));
        }
        if !(self.delta_min > 0.0
            && self.delta_min <= self.delta_init
            && self.delta_init <= self.delta_max
            && self.delta_max.is_finite())
        {
            return Err(Error::invalid(
                "readout.rprop.delta_init",
                format!(
                    "min {} / init {} / max {}",
                    self.delta_min, self.delta_init, self.delta_max
                ),
                "0 < delta_min ≤ delta_init ≤ delta_max < ∞",
            ));
        }
        Ok(())
    }
}

/// The per-weight state of an Rprop run.
#[derive(Debug, Clone)]
pub struct Rprop {
    params: RpropParams,
    delta: Vec<f64>,
    prev_grad: Vec<f64>,
    prev_step: Vec<f64>,
}

impl Rprop {
    /// Fresh state for `n` weights.
    pub fn new(params: RpropParams, n: usize) -> Self {
        Rprop {
            delta: vec![params.delta_init; n],
            prev_grad: vec![0.0; n],
            prev_step: vec![0.0; n],
            params,
        }
    }

    /// Forget all history (a new training problem).
    pub fn reset(&mut self) {
        self.delta.fill(self.params.delta_init);
        self.prev_grad.fill(0.0);
        self.prev_step.fill(0.0);
    }

    /// One update of `weights` from the full-batch gradient `grad`. Written with
    /// selects instead of branches so that it vectorises; every value is the one the
    /// three-case rule gives (same bits as the branching form it replaced).
    pub fn step(&mut self, weights: &mut [f64], grad: &[f64]) {
        let p = &self.params;
        let plus = p.variant == RpropVariant::RpropPlus;
        let n = weights.len();
        let (grad, delta, prev_grad, prev_step) = (
            &grad[..n],
            &mut self.delta[..n],
            &mut self.prev_grad[..n],
            &mut self.prev_step[..n],
        );
        for i in 0..n {
            let g = grad[i];
            let s = prev_grad[i] * g;
            let (grow, flip) = (s > 0.0, s < 0.0);
            let d = delta[i];
            let d = if grow {
                (d * p.eta_plus).min(p.delta_max)
            } else if flip {
                (d * p.eta_minus).max(p.delta_min)
            } else {
                d
            };
            delta[i] = d;
            // Same sign or no history: step against the gradient (none for g = 0).
            let dw = if g == 0.0 { 0.0 } else { -g.signum() * d };
            weights[i] = if flip {
                if plus { weights[i] - prev_step[i] } else { weights[i] }
            } else {
                weights[i] + dw
            };
            prev_step[i] = if flip { 0.0 } else { dw };
            prev_grad[i] = if flip { 0.0 } else { g };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_grows_while_sign_holds_and_irprop_minus_skips_on_flip() {
        let mut r = Rprop::new(RpropParams::default(), 1);
        let mut w = [0.0];
        r.step(&mut w, &[1.0]); // first step: −Δ0
        assert!((w[0] + 0.1).abs() < 1e-15);
        r.step(&mut w, &[2.0]); // same sign: Δ = 0.12
        assert!((w[0] + 0.22).abs() < 1e-15);
        r.step(&mut w, &[-1.0]); // flip: Δ = 0.06, no step
        assert!((w[0] + 0.22).abs() < 1e-15);
        r.step(&mut w, &[-1.0]); // after a flip: plain step with the shrunk Δ
        assert!((w[0] + 0.16).abs() < 1e-15);
    }

    #[test]
    fn rprop_plus_backtracks_on_flip() {
        let mut r = Rprop::new(
            RpropParams {
                variant: RpropVariant::RpropPlus,
                ..Default::default()
            },
            1,
        );
        let mut w = [0.0];
        r.step(&mut w, &[1.0]);
        r.step(&mut w, &[1.0]);
        assert!((w[0] + 0.22).abs() < 1e-15);
        r.step(&mut w, &[-1.0]); // undo the 0.12 step
        assert!((w[0] + 0.1).abs() < 1e-15);
    }

    /// The three-case rule as first written, with branches: the reference for the
    /// select form of `Rprop::step`.
    fn branching_step(r: &mut Rprop, weights: &mut [f64], grad: &[f64]) {
        let p = r.params.clone();
        let plus = p.variant == RpropVariant::RpropPlus;
        for i in 0..weights.len() {
            let g = grad[i];
            let s = r.prev_grad[i] * g;
            if s > 0.0 {
                r.delta[i] = (r.delta[i] * p.eta_plus).min(p.delta_max);
                let dw = -g.signum() * r.delta[i];
                weights[i] += dw;
                r.prev_step[i] = dw;
                r.prev_grad[i] = g;
            } else if s < 0.0 {
                r.delta[i] = (r.delta[i] * p.eta_minus).max(p.delta_min);
                if plus {
                    weights[i] -= r.prev_step[i];
                }
                r.prev_step[i] = 0.0;
                r.prev_grad[i] = 0.0;
            } else {
                let dw = if g == 0.0 { 0.0 } else { -g.signum() * r.delta[i] };
                weights[i] += dw;
                r.prev_step[i] = dw;
                r.prev_grad[i] = g;
            }
        }
    }

    #[test]
    fn select_form_gives_the_bits_of_the_branching_rule() {
        use rand::Rng;
        let mut rng = crate::rng::stream(3, crate::rng::Stream::TestSet);
        for variant in [RpropVariant::IRpropMinus, RpropVariant::RpropPlus] {
            let params = RpropParams {
                variant,
                delta_max: 0.7,
                ..Default::default()
            };
            let n = 64;
            let (mut a, mut b) = (Rprop::new(params.clone(), n), Rprop::new(params, n));
            let mut wa: Vec<f64> = (0..n).map(|_| rng.random_range(-1.0..1.0)).collect();
            let mut wb = wa.clone();
            for _ in 0..500 {
                // Signs that persist, flip and vanish, as in training.
                let g: Vec<f64> = (0..n)
                    .map(|i| match rng.random_range(0..10) {
                        0 => 0.0,
                        1..=3 => -wa[i],
                        _ => wa[i] * rng.random_range(0.1..2.0),
                    })
                    .collect();
                a.step(&mut wa, &g);
                branching_step(&mut b, &mut wb, &g);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(bits(&wa), bits(&wb), "{variant:?} weights");
                assert_eq!(bits(&a.delta), bits(&b.delta), "{variant:?} steps");
                assert_eq!(bits(&a.prev_step), bits(&b.prev_step));
                assert_eq!(bits(&a.prev_grad), bits(&b.prev_grad));
            }
        }
    }

    #[test]
    fn step_sizes_stay_within_bounds() {
        let p = RpropParams {
            delta_max: 0.5,
            ..Default::default()
        };
        let mut r = Rprop::new(p, 1);
        let mut w = [0.0];
        for _ in 0..100 {
            r.step(&mut w, &[1.0]);
        }
        assert_eq!(r.delta[0], 0.5);
    }
}
