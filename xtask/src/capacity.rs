//! The `memory-capacity` tables: every declared reservoir measured by
//! `esfq::capacity` (issue 19), then summarised over its draws. Measurements run in
//! parallel, each a pure function of its seed, and are collected in declaration order,
//! so the tables do not depend on the thread count.

use anyhow::{Context, Result};
use polars::prelude::*;
use rayon::prelude::*;

use esfq::capacity::memory_capacity;
use esfq::esn::Reservoir;

use crate::experiment::Measurement;
use crate::stats::{mean, sample_std as std};

/// One measured draw.
struct Measured<'a> {
    m: &'a Measurement,
    /// MC_k per input.
    per_input: Vec<Vec<f64>>,
}

/// (`memory_capacity`, `memory_capacity_k`): per (reservoir, parameter, value) the
/// size, inputs, draws and the mean, std (ddof 1), min and max over draws of the total
/// MC with the bound N; per (reservoir, parameter, value, input, k) the mean and std
/// over draws of MC_k (input `all`: summed over the inputs).
pub fn tables(measurements: &[Measurement]) -> Result<(DataFrame, DataFrame)> {
    let measured: Vec<Measured> = measurements
        .par_iter()
        .map(|m| -> Result<Measured> {
            let r = Reservoir::generate(&m.params, m.inputs, m.seed)
                .with_context(|| format!("reservoir `{}` {}={}", m.reservoir, m.parameter, m.value))?;
            let mc = memory_capacity(&r, &m.protocol)?;
            Ok(Measured {
                m,
                per_input: mc.per_input,
            })
        })
        .collect::<Result<_>>()?;
    // Groups of draws, in declaration order.
    let mut groups: Vec<Vec<&Measured>> = Vec::new();
    for x in &measured {
        match groups.last_mut() {
            Some(g) if same_group(g[0].m, x.m) => g.push(x),
            _ => groups.push(vec![x]),
        }
    }
    let mut s = Summary::default();
    let mut k = PerK::default();
    for g in &groups {
        let m = g[0].m;
        let totals: Vec<f64> = g.iter().map(|x| x.per_input.iter().flatten().sum()).collect();
        s.reservoir.push(m.reservoir.clone());
        s.parameter.push(m.parameter.clone());
        s.value.push(m.value);
        s.size.push(m.params.size as i64);
        s.inputs.push(m.inputs as i64);
        s.draws.push(g.len() as i64);
        s.mean.push(mean(&totals));
        s.std.push(std(&totals));
        s.min.push(totals.iter().copied().fold(f64::INFINITY, f64::min));
        s.max.push(totals.iter().copied().fold(f64::NEG_INFINITY, f64::max));
        s.bound.push(m.params.size as f64);
        let k_max = g[0].per_input.first().map_or(0, Vec::len);
        let inputs: Vec<(String, Vec<usize>)> = if m.inputs > 1 {
            std::iter::once(("all".to_string(), (0..m.inputs).collect()))
                .chain((0..m.inputs).map(|j| (j.to_string(), vec![j])))
                .collect()
        } else {
            vec![("0".to_string(), vec![0])]
        };
        for (label, which) in inputs {
            for kk in 0..k_max {
                let v: Vec<f64> = g
                    .iter()
                    .map(|x| which.iter().map(|&j| x.per_input[j][kk]).sum())
                    .collect();
                k.reservoir.push(m.reservoir.clone());
                k.parameter.push(m.parameter.clone());
                k.value.push(m.value);
                k.input.push(label.clone());
                k.k.push(kk as i64 + 1);
                k.mean.push(mean(&v));
                k.std.push(std(&v));
            }
        }
    }
    let summary = df!(
        "reservoir" => s.reservoir, "parameter" => s.parameter, "value" => s.value,
        "size" => s.size, "inputs" => s.inputs, "draws" => s.draws,
        "mean_mc" => s.mean, "std_mc" => s.std, "min_mc" => s.min, "max_mc" => s.max, "bound" => s.bound,
    )?;
    let per_k = df!(
        "reservoir" => k.reservoir, "parameter" => k.parameter, "value" => k.value,
        "input" => k.input, "k" => k.k, "mean_mc_k" => k.mean, "std_mc_k" => k.std,
    )?;
    Ok((summary, per_k))
}

fn same_group(a: &Measurement, b: &Measurement) -> bool {
    a.reservoir == b.reservoir && a.parameter == b.parameter && a.value.to_bits() == b.value.to_bits()
}

#[derive(Default)]
struct Summary {
    reservoir: Vec<String>,
    parameter: Vec<String>,
    value: Vec<f64>,
    size: Vec<i64>,
    inputs: Vec<i64>,
    draws: Vec<i64>,
    mean: Vec<f64>,
    std: Vec<f64>,
    min: Vec<f64>,
    max: Vec<f64>,
    bound: Vec<f64>,
}

#[derive(Default)]
struct PerK {
    reservoir: Vec<String>,
    parameter: Vec<String>,
    value: Vec<f64>,
    input: Vec<String>,
    k: Vec<i64>,
    mean: Vec<f64>,
    std: Vec<f64>,
}
