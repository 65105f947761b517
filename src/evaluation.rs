//! Evaluation (spec §6): the fixed test set, greedy test rollouts, goal-reach %.
//!
//! The test set is drawn once from the training start distribution with its own
//! seed, so every run of an experiment faces the same 100 starts; a draw already in
//! the goal or outside the working region is redrawn. After each training episode the
//! greedy policy runs from every test start for the episode's number of cycles, with
//! no exploration and no learning.

use serde::{Deserialize, Serialize};

use crate::episode::Episode;
use crate::memory::Memory;
use crate::plant::{Costs, Delayed, Dynamics, GoalReading, Plant, QueueStart, Region};
use crate::readout::QReadout;
use crate::rng::{Stream, stream};

/// Start states, row-major `size × state_dim`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TestSet {
    /// One start state per entry.
    pub starts: Vec<Vec<f64>>,
}

impl TestSet {
    /// Draw `size` working-region starts from `plant`'s training distribution.
    pub fn draw(plant: &Plant, size: usize, seed: u64) -> Self {
        let mut rng = stream(seed, Stream::TestSet);
        let n = plant.state_dim();
        let starts = (0..size)
            .map(|_| {
                let mut s = vec![0.0; n];
                plant.sample_working_start(&mut rng, &mut s);
                s
            })
            .collect();
        TestSet { starts }
    }

    /// Draw `size` starts uniformly from `start_box` (one [low, high] per state
    /// variable), redrawing any outside the working region or in the goal.
    pub fn draw_box(plant: &Plant, start_box: &[[f64; 2]], size: usize, seed: u64) -> Self {
        use rand::Rng;
        let mut rng = stream(seed, Stream::TestSet);
        let starts = (0..size)
            .map(|_| {
                loop {
                    let s: Vec<f64> = start_box
                        .iter()
                        .map(|&[lo, hi]| lo + (hi - lo) * rng.random::<f64>())
                        .collect();
                    if plant.region(&s) == Region::Working {
                        break s;
                    }
                }
            })
            .collect();
        TestSet { starts }
    }
}

/// The greedy action: the first one of least Q (ties go to the lower index, so the
/// choice is deterministic).
#[inline]
pub fn greedy(q: &[f64]) -> usize {
    let mut best = 0;
    for (a, &v) in q.iter().enumerate().skip(1) {
        if v < q[best] {
            best = a;
        }
    }
    best
}

/// Scale a state for a learner.
#[inline]
pub(crate) fn scale_into(state: &[f64], scale: &[f64], out: &mut [f64]) {
    for ((o, s), k) in out.iter_mut().zip(state).zip(scale) {
        *o = s * k;
    }
}

/// Outcome of the greedy policy over the whole test set.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TestResult {
    /// Share of test episodes that succeeded [%]: that ended in the goal, or, when the
    /// goal does not end an episode ([`GoalReading::NonTerminal`]), that were inside
    /// the goal at their last cycle.
    pub goal_reach_pct: f64,
    /// Share that ended outside the working region [%].
    pub failure_pct: f64,
    /// Mean summed transition cost per test episode.
    pub mean_cost: f64,
    /// Mean number of cycles per test episode.
    pub mean_length: f64,
    /// Under a non-terminal goal only: the share of test episodes that were inside the
    /// goal after some cycle [%].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub entered_goal_pct: Option<f64>,
    /// Under a non-terminal goal only: the share of all test cycles (test starts ×
    /// decisions) after which the plant was inside the goal [%]; an episode that fails
    /// spends its remaining cycles outside.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal_time_pct: Option<f64>,
}

/// Everything the greedy policy needs to act: plant, episode rules, memory, readout.
pub struct Policy<'a> {
    /// The plant.
    pub plant: &'a Plant,
    /// Length, delay, queue start and goal reading of a test episode.
    pub episode: Episode,
    /// The learner's memory.
    pub memory: &'a Memory,
    /// The learner's readout.
    pub readout: &'a mut QReadout,
}

/// One greedy test run, recorded cycle by cycle (for figures of a learned policy).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Trace {
    /// Index of the test start it ran from.
    pub start_index: usize,
    /// Names of the state variables, with units.
    pub state_names: Vec<String>,
    /// Plant states s_0 … s_T.
    pub states: Vec<Vec<f64>>,
    /// What the learner saw at each of s_0 … s_T (reservoir activations for ESFQ).
    pub features: Vec<Vec<f64>>,
    /// Force chosen at each cycle [N].
    pub chosen_force: Vec<f64>,
    /// Force that acted on the plant at each cycle, after the delay [N]; none while
    /// the plant waited for its queue ([`QueueStart::Wait`]).
    pub applied_force: Vec<Option<f64>>,
    /// Region after the last cycle.
    pub end: Region,
}

/// Share [%] of the test starts that leave the working region before the agent's
/// choices can act freely, whatever they are: no controller brings these to the goal,
/// so 100 minus this bounds every learner's goal reach from above (spec §8). Under
/// [`QueueStart::NullAction`], the starts that fail during the d cycles of null action;
/// under [`QueueStart::Wait`], none (the first choice acts on the start state); under
/// [`QueueStart::FirstChoice`], those from which every force, held for the d + 1
/// cycles before the second choice acts, fails.
pub fn lost_before_first_action(plant: &Plant, tests: &TestSet, episode: &Episode) -> f64 {
    if tests.starts.is_empty() {
        return 0.0;
    }
    // Fails before the goal ends the episode (when it does).
    let fails_holding = |start: &[f64], force: f64, cycles: usize| {
        let mut s = start.to_vec();
        for _ in 0..cycles {
            plant.step(&mut s, force);
            match plant.region(&s) {
                Region::Failure => return true,
                Region::Goal if episode.goal.ends(Region::Goal) => return false,
                _ => {}
            }
        }
        false
    };
    let d = episode.delay;
    let lost = tests
        .starts
        .iter()
        .filter(|s| match episode.queue {
            QueueStart::NullAction => fails_holding(s, episode.null_action, d),
            QueueStart::Wait => false,
            QueueStart::FirstChoice => plant.actions().iter().all(|&a| fails_holding(s, a, d + 1)),
        })
        .count();
    100.0 * lost as f64 / tests.starts.len() as f64
}

/// Run the greedy policy from every start of `tests` for `cycles` cycles, all
/// episodes in lockstep (one readout evaluation per cycle for the episodes still
/// running).
pub fn evaluate(policy: &mut Policy, tests: &TestSet, costs: &Costs) -> TestResult {
    rollout(policy, &tests.starts, costs, None)
}

/// The greedy run from test start `index`, recorded.
pub fn trace(policy: &mut Policy, tests: &TestSet, index: usize, costs: &Costs) -> Trace {
    let mut trace = Trace {
        start_index: index,
        state_names: policy.plant.state_names().iter().map(|s| s.to_string()).collect(),
        states: Vec::new(),
        features: Vec::new(),
        chosen_force: Vec::new(),
        applied_force: Vec::new(),
        end: Region::Working,
    };
    rollout(
        policy,
        std::slice::from_ref(&tests.starts[index]),
        costs,
        Some(&mut trace),
    );
    trace
}

/// The lockstep greedy rollout behind [`evaluate`] and [`trace`]; a trace records
/// the first episode of the batch.
fn rollout(policy: &mut Policy, starts: &[Vec<f64>], costs: &Costs, mut trace: Option<&mut Trace>) -> TestResult {
    let plant = policy.plant;
    let (n, b) = (plant.state_dim(), starts.len());
    let actions = plant.actions();
    let max_force = actions
        .iter()
        .fold(0.0f64, |m, a| m.max(a.abs()))
        .max(f64::MIN_POSITIVE);
    let scale = plant.input_scale();
    let mut envs: Vec<Delayed<Plant>> = starts
        .iter()
        .map(|s| {
            let mut e = policy.episode.env(plant.clone());
            e.reset(s);
            e
        })
        .collect();
    let mut scaled = vec![0.0; b * n];
    for (e, out) in envs.iter().zip(scaled.chunks_exact_mut(n)) {
        scale_into(e.state(), scale, out);
    }
    let mut tracker = policy.memory.start(&scaled);
    let f = policy.memory.feature_dim();
    if let Some(t) = trace.as_deref_mut() {
        t.states.push(envs[0].state().to_vec());
        t.features.push(tracker.features()[..f].to_vec());
    }
    let na = actions.len();
    let mut q = vec![0.0; b * na];
    let mut chosen = vec![0.0; b];
    let mut done: Vec<Option<Region>> = vec![None; b];
    let mut cost = vec![0.0; b];
    let mut length = vec![0usize; b];
    let mut inside = vec![0usize; b];
    let goal = policy.episode.goal;
    // Row r of the tracker, `scaled` and `chosen` is episode `active[r]`: an episode
    // that has ended leaves the batch, so the readout and the memory only run on the
    // episodes still going (most test episodes end long before the last one).
    let mut active: Vec<usize> = (0..b).collect();
    for _ in 0..policy.episode.decisions() {
        let rows = active.len();
        policy.readout.q_values(tracker.features(), &mut q[..rows * na]);
        let mut first = None;
        let mut ended = false;
        for (r, &i) in active.iter().enumerate() {
            let a = greedy(&q[r * na..(r + 1) * na]);
            let tr = envs[i].step(actions[a]);
            chosen[r] = actions[a] / max_force;
            cost[i] += costs.of(tr.region);
            length[i] += 1;
            inside[i] += usize::from(tr.region == Region::Goal);
            if goal.ends(tr.region) {
                done[i] = Some(tr.region);
                ended = true;
            }
            scale_into(envs[i].state(), scale, &mut scaled[r * n..(r + 1) * n]);
            if i == 0 {
                first = Some((actions[a], tr));
            }
        }
        policy
            .memory
            .observe(&mut tracker, &scaled[..rows * n], &chosen[..rows]);
        if let (Some(t), Some((force, tr))) = (trace.as_deref_mut(), first) {
            t.states.push(envs[0].state().to_vec());
            t.features.push(tracker.features()[..f].to_vec());
            t.chosen_force.push(force);
            t.applied_force.push(tr.applied_force);
            t.end = tr.region;
        }
        if done.iter().all(Option::is_some) {
            break;
        }
        // `scaled` and `chosen` are rewritten for every remaining row next cycle; only
        // the tracker carries state across cycles.
        if ended {
            let keep: Vec<bool> = active.iter().map(|&i| done[i].is_none()).collect();
            tracker.retain(&keep);
            active.retain(|&i| done[i].is_none());
        }
    }
    let share = |n: usize| 100.0 * n as f64 / b as f64;
    let count = |r: Region| done.iter().filter(|d| **d == Some(r)).count();
    let (reach, entered, time) = match goal {
        GoalReading::Terminal => (share(count(Region::Goal)), None, None),
        GoalReading::NonTerminal => {
            // Still running at the horizon and inside the goal at its last cycle.
            let at_end = (0..b)
                .filter(|&i| done[i].is_none() && plant.region(envs[i].state()) == Region::Goal)
                .count();
            let total = (b * policy.episode.decisions()).max(1);
            (
                share(at_end),
                Some(share(inside.iter().filter(|&&k| k > 0).count())),
                Some(100.0 * inside.iter().sum::<usize>() as f64 / total as f64),
            )
        }
    };
    TestResult {
        goal_reach_pct: reach,
        failure_pct: share(count(Region::Failure)),
        mean_cost: cost.iter().sum::<f64>() / b as f64,
        mean_length: length.iter().sum::<usize>() as f64 / b as f64,
        entered_goal_pct: entered,
        goal_time_pct: time,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn starts_lost_during_the_delay_grow_with_it_and_bound_goal_reach() {
        let plant = Plant::by_name("cartpole").unwrap();
        let tests = TestSet::draw(&plant, 100, 2015);
        let lost: Vec<f64> = (0..=30)
            .map(|d| lost_before_first_action(&plant, &tests, &Episode::literal(200, d, 0.0)))
            .collect();
        assert_eq!(lost[0], 0.0);
        assert!(lost.windows(2).all(|w| w[0] <= w[1]), "{lost:?}");
        // Measured: 4 % at d = 5, 57 % at d = 10, every start by d = 28.
        assert_eq!((lost[5], lost[10], lost[30]), (4.0, 57.0, 100.0));
        // Under the other readings of the queue's start.
        let under = |queue, d| {
            let e = Episode {
                queue,
                ..Episode::literal(200, d, 0.0)
            };
            lost_before_first_action(&plant, &tests, &e)
        };
        assert!(
            (0..=30).all(|d| under(QueueStart::Wait, d) == 0.0),
            "waiting loses nothing"
        );
        let first: Vec<f64> = (0..=30).map(|d| under(QueueStart::FirstChoice, d)).collect();
        assert!(first.windows(2).all(|w| w[0] <= w[1]), "{first:?}");
        // Measured: a force held for d + 1 cycles throws the pole far more often than
        // the null force does; 7 % never fail, as a constant push carries them through
        // the goal (the constant-force floor).
        assert_eq!((first[0], first[5], first[10], first[30]), (0.0, 1.0, 93.0, 93.0));
        let car = Plant::by_name("mountain-car").unwrap();
        let t = TestSet::draw(&car, 100, 2015);
        assert_eq!(lost_before_first_action(&car, &t, &Episode::literal(300, 30, 0.0)), 0.0);
    }

    #[test]
    fn trace_replays_the_test_run_it_records() {
        use crate::config::RunConfig;
        use crate::learner::Learner;
        let mut c = RunConfig::from_toml(
            "delay = 2\nepisodes = 2\ntrace_start = 3\n[plant]\nkind = \"mountain-car\"\n[memory]\nkind = \"reservoir\"\nwashout = 30\n[readout]\nkind = \"ridge\"\n",
        )
        .unwrap();
        c.test.size = 10;
        let record = Learner::run(&c, &mut ()).unwrap();
        let t = record.trace.expect("trace asked for");
        let cycles = t.chosen_force.len();
        assert!((1..=300).contains(&cycles));
        assert_eq!(
            (t.states.len(), t.features.len(), t.applied_force.len()),
            (cycles + 1, cycles + 1, cycles)
        );
        assert_eq!(t.states[0], record.test_set.starts[3]);
        // Replaying the recorded chosen forces through a delayed plant gives the same states.
        let plant = Plant::by_name("mountain-car").unwrap();
        let mut env = Delayed::new(plant.clone(), 2, 0.0);
        env.reset(&t.states[0]);
        for (k, &force) in t.chosen_force.iter().enumerate() {
            let tr = env.step(force);
            assert_eq!(tr.applied_force, t.applied_force[k]);
            assert_eq!(env.state(), &t.states[k + 1][..]);
        }
        assert_eq!(
            &t.applied_force[..2],
            &[Some(0.0), Some(0.0)],
            "the delay queue starts with the null action"
        );
        assert_eq!(plant.region(t.states.last().unwrap()), t.end);
        assert_eq!(t.features[0].len(), 20);
    }

    #[test]
    fn greedy_takes_the_least_q_and_the_first_on_ties() {
        assert_eq!(greedy(&[0.3, 0.1, 0.2]), 1);
        assert_eq!(greedy(&[0.5, 0.5]), 0);
    }

    #[test]
    fn test_set_is_fixed_by_its_seed_and_lies_in_the_working_region() {
        let plant = Plant::by_name("cartpole").unwrap();
        let a = TestSet::draw(&plant, 100, 2015);
        assert_eq!(a, TestSet::draw(&plant, 100, 2015));
        assert_ne!(a, TestSet::draw(&plant, 100, 2016));
        assert!(a.starts.iter().all(|s| plant.region(s) == Region::Working));
    }
}
