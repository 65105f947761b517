//! The searched space (Table 5.1) in the unit cube: every optimised parameter is one
//! coordinate in [0, 1], decoded into the run-config value it sets. Discrete
//! coordinates are snapped to the centre of their value's bin, so that two proposals
//! of the same configuration are equal coordinate for coordinate.

use anyhow::{Result, bail};
use toml::{Table, Value};

use crate::experiment::{ParameterDecl, ParameterKind};

/// Distance of an open interval end from the end, in unit coordinates.
const OPEN_END: f64 = 1e-4;

/// One searched coordinate.
#[derive(Debug, Clone)]
pub enum Dim {
    /// A real interval, uniform (`log = false`) or log-uniform.
    Real {
        lo: f64,
        hi: f64,
        log: bool,
        open_low: bool,
        open_high: bool,
    },
    /// One of ordered values (the surrogate may split between neighbours).
    Ordinal(Vec<Value>),
    /// One of unordered names (the surrogate splits one against the rest).
    Categorical(Vec<Value>),
}

/// A searched parameter: the run-config key it sets and its coordinate.
#[derive(Debug, Clone)]
pub struct Coordinate {
    pub key: String,
    pub dim: Dim,
    /// Settings of earlier coordinates under which this one applies (`requires`);
    /// empty: always.
    pub requires: Vec<(String, Value)>,
}

/// The space: the searched coordinates, and the fixed settings every point gets.
#[derive(Debug, Clone)]
pub struct Space {
    pub coords: Vec<Coordinate>,
    pub fixed: Vec<(String, Value)>,
}

impl Space {
    /// The space of `parameters` for a readout of kind `readout` (parameters with a
    /// `when` for another readout are left out); `fixed` parameters need a `value`.
    pub fn new(parameters: &[ParameterDecl], readout: &str) -> Result<Space> {
        let mut coords = Vec::new();
        let mut fixed = Vec::new();
        for p in parameters {
            if p.when.as_deref().is_some_and(|w| w != readout) {
                continue;
            }
            if !p.is_optimized() {
                match &p.value {
                    Some(v) => fixed.push((p.key.clone(), v.clone())),
                    None => bail!("parameter `{}` is not optimised: it needs `value = …`", p.name),
                }
                continue;
            }
            let choices = || p.choices.clone().unwrap_or_default();
            let dim = match p.kind {
                ParameterKind::Real | ParameterKind::LogReal => {
                    let [lo, hi] = p.range.expect("validated when loaded");
                    Dim::Real {
                        lo,
                        hi,
                        log: p.kind == ParameterKind::LogReal,
                        open_low: p.open_low,
                        open_high: p.open_high,
                    }
                }
                ParameterKind::Choice => Dim::Ordinal(choices()),
                ParameterKind::Categorical => Dim::Categorical(choices()),
                ParameterKind::Fixed => bail!("parameter `{}`: a fixed parameter cannot be optimised", p.name),
            };
            coords.push(Coordinate {
                key: p.key.clone(),
                dim,
                requires: p.requires.clone().unwrap_or_default().into_iter().collect(),
            });
        }
        if coords.is_empty() {
            bail!("the search space has no optimised parameter for a `{readout}` readout");
        }
        Ok(Space { coords, fixed })
    }

    /// Number of coordinates.
    pub fn dims(&self) -> usize {
        self.coords.len()
    }

    /// Which coordinates are categorical (for the surrogate).
    pub fn categorical(&self) -> Vec<bool> {
        self.coords
            .iter()
            .map(|c| matches!(c.dim, Dim::Categorical(_)))
            .collect()
    }

    /// The canonical form of a point: clamped into [0, 1], open ends kept off,
    /// discrete coordinates at their bin centres, coordinates that do not apply at
    /// their canonical value.
    pub fn snap(&self, u: &[f64]) -> Vec<f64> {
        let mut v = self.snap_each(u);
        // A coordinate whose `requires` fail sets nothing: it takes one canonical value,
        // so that two points of the same configuration are equal (and not two trials).
        let canonical = self.snap_each(&vec![0.5; self.coords.len()]);
        for (i, on) in self.active(&v).into_iter().enumerate() {
            if !on {
                v[i] = canonical[i];
            }
        }
        v
    }

    /// Each coordinate snapped on its own.
    fn snap_each(&self, u: &[f64]) -> Vec<f64> {
        self.coords
            .iter()
            .zip(u)
            .map(|(c, &x)| {
                let x = if x.is_finite() { x.clamp(0.0, 1.0) } else { 0.5 };
                match &c.dim {
                    Dim::Real {
                        open_low, open_high, ..
                    } => {
                        let lo = if *open_low { OPEN_END } else { 0.0 };
                        let hi = if *open_high { 1.0 - OPEN_END } else { 1.0 };
                        x.clamp(lo, hi)
                    }
                    Dim::Ordinal(v) | Dim::Categorical(v) => {
                        let k = v.len();
                        let i = ((x * k as f64) as usize).min(k - 1);
                        (i as f64 + 0.5) / k as f64
                    }
                }
            })
            .collect()
    }

    /// Index of the value of discrete coordinate `c` at unit position `x`.
    pub fn index(&self, c: usize, x: f64) -> usize {
        match &self.coords[c].dim {
            Dim::Ordinal(v) | Dim::Categorical(v) => ((x * v.len() as f64) as usize).min(v.len() - 1),
            Dim::Real { .. } => 0,
        }
    }

    /// The value of each coordinate at the (snapped) point `u`.
    pub fn decode(&self, u: &[f64]) -> Vec<Value> {
        self.coords
            .iter()
            .enumerate()
            .map(|(i, c)| match &c.dim {
                Dim::Real { lo, hi, log, .. } => {
                    let v = if *log {
                        (lo.ln() + u[i] * (hi.ln() - lo.ln())).exp()
                    } else {
                        lo + u[i] * (hi - lo)
                    };
                    Value::Float(v)
                }
                Dim::Ordinal(v) | Dim::Categorical(v) => v[self.index(i, u[i])].clone(),
            })
            .collect()
    }

    /// Whether each coordinate applies at `u`: its `requires` hold there.
    pub fn active(&self, u: &[f64]) -> Vec<bool> {
        let values = self.decode(u);
        self.coords
            .iter()
            .map(|c| {
                c.requires.iter().all(|(k, want)| {
                    self.coords
                        .iter()
                        .position(|o| &o.key == k)
                        .is_some_and(|i| &values[i] == want)
                })
            })
            .collect()
    }

    /// The point as run-config settings (dotted keys), fixed settings included; a
    /// coordinate whose `requires` do not hold is left out.
    pub fn settings(&self, u: &[f64]) -> Table {
        let mut t = Table::new();
        for (k, v) in &self.fixed {
            t.insert(k.clone(), v.clone());
        }
        for ((c, v), on) in self.coords.iter().zip(self.decode(u)).zip(self.active(u)) {
            if on {
                t.insert(c.key.clone(), v);
            }
        }
        t
    }

    /// A neighbour of `u` along coordinate `c` (local search): a real coordinate
    /// moves by a normal step of `sigma`, a discrete one takes another value.
    pub fn neighbour<R: rand::Rng + ?Sized>(&self, u: &[f64], c: usize, sigma: f64, rng: &mut R) -> Vec<f64> {
        let mut v = u.to_vec();
        match &self.coords[c].dim {
            Dim::Real { .. } => {
                // Box–Muller from two uniforms: the normal step, without another crate.
                let (a, b): (f64, f64) = (rng.random::<f64>().max(1e-12), rng.random());
                let z = (-2.0 * a.ln()).sqrt() * (std::f64::consts::TAU * b).cos();
                v[c] = u[c] + sigma * z;
            }
            Dim::Ordinal(vals) | Dim::Categorical(vals) => {
                let k = vals.len();
                if k > 1 {
                    let now = self.index(c, u[c]);
                    let mut other = rng.random_range(0..k - 1);
                    if other >= now {
                        other += 1;
                    }
                    v[c] = (other as f64 + 0.5) / k as f64;
                }
            }
        }
        self.snap(&v)
    }
}
