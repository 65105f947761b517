//! Task probes from the command line (issue 19; the `probes` target will tabulate
//! them): what each memory's features hold of the delayed cart-pole's hidden state
//! under random ±10 N forces, as cross-validated R² (`esfq::probe`).
//!
//!     cargo run --release --example probe -- [delay] [episodes]

use esfq::esn::ReservoirParams;
use esfq::memory::MemoryConfig;
use esfq::plant::Plant;
use esfq::probe::{ProbeConfig, probe};

fn main() -> anyhow::Result<()> {
    let args: Vec<usize> = std::env::args().skip(1).map(|a| a.parse()).collect::<Result<_, _>>()?;
    let delay = args.first().copied().unwrap_or(3);
    let episodes = args.get(1).copied().unwrap_or(1000);
    let c = ProbeConfig {
        delay,
        episodes,
        ..ProbeConfig::default()
    };
    let reservoir = |p: ReservoirParams| MemoryConfig::Reservoir(p);
    let memories = [
        ("reservoir (default)", reservoir(ReservoirParams::default())),
        (
            "reservoir, action fed back",
            reservoir(ReservoirParams {
                action_feedback: true,
                ..ReservoirParams::default()
            }),
        ),
        (
            "reservoir ⊕ s_t, action fed back",
            reservoir(ReservoirParams {
                action_feedback: true,
                state_to_readout: true,
                ..ReservoirParams::default()
            }),
        ),
        ("delay line (L = d)", MemoryConfig::DelayLine { length: None }),
        ("augmented state", MemoryConfig::AugmentedState { length: None }),
    ];
    let plant = Plant::by_name("cartpole")?;
    println!("delay {delay}, {episodes} episodes of random ±10 N; cross-validated R² (5 contiguous folds)");
    println!(
        "{:<34} {:>6} {:>24} {:>28} {:>24}",
        "memory", "rows", "s_t (θ, θ̇, x, ẋ)", "forces in flight", "s_{t-k}, k = 1..5"
    );
    let fmt = |v: &[f64]| v.iter().map(|x| format!("{x:.2}")).collect::<Vec<_>>().join(" ");
    for (name, m) in memories {
        let p = probe(&m, &plant, &c)?;
        println!(
            "{name:<34} {:>6} {:>24} {:>28} {:>24}",
            p.rows,
            fmt(&p.state),
            fmt(&p.in_flight),
            fmt(&p.past)
        );
    }
    Ok(())
}
