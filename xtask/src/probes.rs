//! The `probes` tables: every declared memory probed by `esfq::probe` (issue 19) per
//! behaviour, delay and behaviour seed, then summarised over the seeds. Probes run in
//! parallel, each a pure function of its seed and, under a learned behaviour, of the
//! cached run whose policy acts; they are collected in declaration order.

use anyhow::{Context, Result, anyhow, bail};
use polars::prelude::*;
use rayon::prelude::*;

use esfq::learner::Learner;
use esfq::probe::{Behaviour, probe_under};

use crate::cache::{Cache, Lookup};
use crate::experiment::{BehaviourJob, ProbeJob};
use crate::stats::{mean, sample_std};

/// (`probes`, `probe_summary`): one row per (memory, behaviour, delay, seed, target,
/// index) with the cross-validated R² (target `state` indexes the state variables from
/// 1, `in_flight` the forces in flight from the one to act next, `past` the k of
/// s_{t−k}); and per (memory, behaviour, delay, target) the mean over seeds and indices
/// with the seeds' std of the per-seed means, plus the rows decoded from. `behaviour` is
/// `random` or the learner whose policy acts.
pub fn tables(jobs: &[ProbeJob], cache: &Cache) -> Result<(DataFrame, DataFrame)> {
    let results: Vec<_> = jobs
        .par_iter()
        .map(|j| {
            run(j, cache).with_context(|| {
                format!(
                    "probe `{}` under {} d={} seed {}",
                    j.memory_name,
                    j.behaviour.name(),
                    j.config.delay,
                    j.seed_index
                )
            })
        })
        .collect::<Result<_>>()?;
    let (mut name, mut behaviour, mut delay, mut seed, mut target, mut index, mut r2) =
        (vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
    for (j, r) in jobs.iter().zip(&results) {
        for (t, values) in r.targets() {
            for (i, v) in values.iter().enumerate() {
                name.push(j.memory_name.clone());
                behaviour.push(j.behaviour.name().to_string());
                delay.push(j.config.delay as i64);
                seed.push(j.seed_index as i64);
                target.push(t.to_string());
                index.push(i as i64 + 1);
                r2.push(*v);
            }
        }
    }
    // Summary per (memory, behaviour, delay, target), in the jobs' order.
    let (mut sn, mut sb, mut sd, mut st, mut sm, mut ss, mut sr, mut sseeds) =
        (vec![], vec![], vec![], vec![], vec![], vec![], vec![], vec![]);
    let mut i = 0;
    while i < jobs.len() {
        let mut k = i;
        while k < jobs.len()
            && jobs[k].memory_name == jobs[i].memory_name
            && jobs[k].behaviour.name() == jobs[i].behaviour.name()
            && jobs[k].config.delay == jobs[i].config.delay
        {
            k += 1;
        }
        for (n, (t, _)) in results[i].targets().into_iter().enumerate() {
            let per_seed: Vec<f64> = results[i..k]
                .iter()
                .map(|r| mean(r.targets()[n].1))
                .filter(|v| v.is_finite())
                .collect();
            if per_seed.is_empty() {
                continue;
            }
            sn.push(jobs[i].memory_name.clone());
            sb.push(jobs[i].behaviour.name().to_string());
            sd.push(jobs[i].config.delay as i64);
            st.push(t.to_string());
            sm.push(mean(&per_seed));
            ss.push(sample_std(&per_seed));
            sr.push(mean(&results[i..k].iter().map(|r| r.rows as f64).collect::<Vec<_>>()));
            sseeds.push((k - i) as i64);
        }
        i = k;
    }
    let long = df!(
        "memory" => name, "behaviour" => behaviour, "delay" => delay, "seed" => seed, "target" => target, "index" => index, "r2" => r2,
    )?;
    let summary = df!(
        "memory" => sn, "behaviour" => sb, "delay" => sd, "target" => st, "seeds" => sseeds,
        "mean_r2" => sm, "std_r2" => ss, "mean_rows" => sr,
    )?;
    Ok((long, summary))
}

/// One probe under its behaviour: a learned one is the cached run's best-episode
/// policy, rebuilt from its config with the weights its held-out record stores.
fn run(j: &ProbeJob, cache: &Cache) -> Result<esfq::probe::ProbeResult> {
    match &j.behaviour {
        BehaviourJob::Random => Ok(probe_under(&j.memory, &j.plant, &j.config, &mut Behaviour::Random)?),
        BehaviourJob::Learned { cell, epsilon, .. } => {
            let record = match cache.lookup(cell) {
                Lookup::Hit(f) => f.record,
                Lookup::Missing => bail!(
                    "the behaviour's run {} is not cached: run `cargo xtask reproduce` of a target of experiment `{}` \
                     at this profile first (for esfq-vs-nfq: fig5.7)",
                    cell.identity.label(),
                    cell.identity.experiment
                ),
                Lookup::Corrupt(why) => bail!("{}: {why}", cache.path(&cell.key).display()),
            };
            let weights = record
                .held_out
                .as_ref()
                .map(|h| h.best_weights.0.clone())
                .ok_or_else(|| {
                    anyhow!(
                        "the behaviour's run {} has no held-out record, which stores its best policy's weights",
                        cell.identity.label()
                    )
                })?;
            let mut learner = Learner::new(&cell.config)?;
            learner.set_readout_weights(&weights)?;
            let mut b = Behaviour::Learned {
                actor: learner.actor(),
                epsilon: *epsilon,
            };
            Ok(probe_under(&j.memory, &j.plant, &j.config, &mut b)?)
        }
    }
}
