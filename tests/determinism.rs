//! Every run is a pure function of (config, seed): the same record, bit for bit,
//! run twice or on a rayon pool of one or two threads, in any order.

use esfq::config::RunConfig;
use esfq::learner::Learner;
use rayon::prelude::*;

fn configs() -> Vec<RunConfig> {
    let texts = [
        // ESFQ, MLP readout, delayed cart-pole
        "delay = 3\nepisodes = 6\nseed = 1\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"reservoir\"\nsize = 20\nwashout = 5\n\
         [readout]\nkind = \"mlp\"\nepochs = 50\n",
        // delay-line NFQ
        "delay = 2\nepisodes = 6\nseed = 2\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"delay_line\"\n\
         [readout]\nkind = \"mlp\"\nepochs = 50\n",
        // ridge ESFQ with exploration on the mountain car, orthogonal reservoir
        "delay = 2\nepisodes = 6\nseed = 3\nepsilon = 0.1\n[plant]\nkind = \"mountain-car\"\n\
         [memory]\nkind = \"reservoir\"\ninit = \"orthogonal\"\nwashout = 30\n[readout]\nkind = \"ridge\"\n",
        // a large reservoir (the packed kernel) with a wide ridge readout (the dual)
        "delay = 1\nepisodes = 5\nseed = 5\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"reservoir\"\nsize = 300\nwashout = 2\n\
         [readout]\nkind = \"ridge\"\nregularization = 0.01\n",
        // augmented state, Rprop+, reinitialised each iteration
        "delay = 4\nepisodes = 6\nseed = 4\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"augmented_state\"\n\
         [readout]\nkind = \"mlp\"\nepochs = 50\nreinit_each_iteration = true\n[readout.rprop]\nvariant = \"rprop+\"\n",
    ];
    texts.iter().map(|t| RunConfig::from_toml(t).unwrap()).collect()
}

/// The record as JSON without wall times: equal strings mean equal bits (JSON
/// prints shortest round-trip floats, and distinguishes −0).
fn fingerprint(config: &RunConfig) -> String {
    serde_json::to_string(&Learner::run(config, &mut ()).unwrap().without_timing()).unwrap()
}

fn on_pool(threads: usize, configs: &[RunConfig], reverse: bool) -> Vec<String> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
    let mut order: Vec<usize> = (0..configs.len()).collect();
    if reverse {
        order.reverse();
    }
    let mut out: Vec<(usize, String)> =
        pool.install(|| order.par_iter().map(|&i| (i, fingerprint(&configs[i]))).collect());
    out.sort_by_key(|(i, _)| *i);
    out.into_iter().map(|(_, s)| s).collect()
}

#[test]
fn same_config_and_seed_give_bitwise_identical_records_for_any_thread_count_and_order() {
    let configs = configs();
    let sequential: Vec<String> = configs.iter().map(fingerprint).collect();
    assert_eq!(
        sequential,
        configs.iter().map(fingerprint).collect::<Vec<_>>(),
        "second sequential run differs"
    );
    assert_eq!(sequential, on_pool(1, &configs, false), "1 thread differs");
    assert_eq!(
        sequential,
        on_pool(2, &configs, true),
        "2 threads, reversed order, differ"
    );
}

#[test]
fn another_seed_gives_another_record() {
    let mut c = configs().remove(0);
    let a = fingerprint(&c);
    c.seed += 1;
    assert_ne!(a, fingerprint(&c));
}
