//! Learning is real: short runs that must beat the best constant-force policy by a
//! clear margin. Floors are measured values with margin (see each test).

use esfq::config::RunConfig;
use esfq::evaluation::TestSet;
use esfq::learner::Learner;
use esfq::plant::{Delayed, Dynamics, Region};

/// Goal-reach % of the best policy that always pushes with one force, on the same
/// test set and delay: what a learner must beat to have learned anything.
fn best_constant_policy(config: &RunConfig) -> f64 {
    let tests = TestSet::draw(&config.plant, config.test.size, config.test.seed);
    let plant = &config.plant;
    plant
        .actions()
        .iter()
        .map(|&force| {
            let goals = tests
                .starts
                .iter()
                .filter(|s| {
                    let mut env = Delayed::new(plant.clone(), config.delay, config.null_action);
                    env.reset(s);
                    (0..config.cycles())
                        .map(|_| env.step(force).region)
                        .find(|r| r.is_terminal())
                        == Some(Region::Goal)
                })
                .count();
            100.0 * goals as f64 / tests.starts.len() as f64
        })
        .fold(0.0, f64::max)
}

#[test]
fn esfq_with_ridge_readout_learns_mountain_car_with_delay_2() {
    let mut config = RunConfig::from_toml(
        "delay = 2\nepisodes = 30\nepsilon = 0.1\n[plant]\nkind = \"mountain-car\"\n\
         [memory]\nkind = \"reservoir\"\nsize = 20\nspectral_radius = 0.4\nwashout = 30\n\
         [readout]\nkind = \"ridge\"\nregularization = 10.0\n",
    )
    .unwrap();
    let baseline = best_constant_policy(&config);
    let best = (0..5u64)
        .map(|seed| {
            config.seed = seed;
            Learner::run(&config, &mut ()).unwrap().max_goal_reach()
        })
        .fold(0.0, f64::max);
    // Measured at this commit: baseline 12 %, best seed of 0..5 39 % (seed 3).
    assert!(
        best >= 25.0 && best >= baseline + 10.0,
        "best {best} %, constant-force baseline {baseline} %"
    );
}

#[test]
fn memoryless_nfq_learns_cartpole_without_delay() {
    let config = RunConfig::from_toml(
        "delay = 0\nepisodes = 40\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"delay_line\"\nlength = 0\n\
         [readout]\nkind = \"mlp\"\n",
    )
    .unwrap();
    let baseline = best_constant_policy(&config);
    let record = Learner::run(&config, &mut ()).unwrap();
    // Measured at this commit: 48 % at episode 35. A constant force reaches 7 %: the
    // goal ignores velocities, so a pole swinging through it counts.
    let best = record.max_goal_reach();
    assert!(
        best >= 25.0 && best >= baseline + 15.0,
        "best {best} %, constant-force baseline {baseline} %"
    );
}
