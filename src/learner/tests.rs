//! The executor on small runs: held-out evaluation, ties, batches, delays, hints,
//! the goal readings and the second test.

use super::hints::hint_draws;
use super::*;

/// The held-out evaluation runs after training and changes nothing the episodes
/// recorded; its stored weights restore the best episode's policy exactly, for
/// every readout kind.
#[test]
fn the_held_out_evaluation_restores_the_best_policy_and_leaves_training_alone() {
    for readout in [
        "kind = \"mlp\"",
        "kind = \"mlp\"\nprecision = \"f64\"",
        "kind = \"ridge\"",
    ] {
        let mut c = RunConfig::from_toml(&format!(
            "delay = 1\nepisodes = 6\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"delay_line\"\n[readout]\n{readout}\n"
        ))
        .unwrap();
        c.test.size = 30;
        if let crate::readout::ReadoutConfig::Mlp(m) = &mut c.readout {
            m.epochs = 40;
        }
        let plain = Learner::run(&c, &mut ()).unwrap();
        assert!(plain.held_out.is_none());
        c.test.held_out = Some(crate::config::HeldOutConfig {
            size: 50,
            seed: 99,
            first_reaching: None,
        });
        let with = Learner::run(&c, &mut ()).unwrap();
        assert_eq!(
            plain.without_timing().episodes,
            with.without_timing().episodes,
            "{readout}"
        );
        let h = with.held_out.clone().expect("asked for");
        // The best episode is the first one at the maximum.
        let first_max = with
            .episodes
            .iter()
            .find(|e| e.test.goal_reach_pct == with.max_goal_reach())
            .unwrap()
            .episode;
        assert_eq!(h.best_episode, first_max, "{readout}");
        // The stored weights, in a learner that never trained, give the same result.
        let starts = TestSet::draw(&c.plant, 50, 99);
        let mut fresh = Learner::new(&c).unwrap();
        fresh.set_readout_weights(&h.best_weights.0).unwrap();
        assert_eq!(fresh.evaluate_on(&starts), h.best, "{readout}");
        // And they survive the cell file's JSON bit for bit.
        let back: HeldOutRecord = serde_json::from_str(&serde_json::to_string(&h).unwrap()).unwrap();
        assert_eq!(back, h);
        assert!(fresh.set_readout_weights(&h.best_weights.0[1..]).is_err());
    }
}

/// `test.held_out.first_reaching` evaluates the first policy to reach the threshold
/// on the held-out starts, exactly as the stored weights of that episode would, and
/// changes nothing else in the record; absent, it leaves no trace in config or record.
#[test]
fn the_first_policy_to_reach_a_threshold_is_judged_on_the_held_out_starts() {
    let mut c = RunConfig::from_toml(
        "delay = 0\nepisodes = 8\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"augmented_state\"\n[test.held_out]\nsize = 40\nseed = 7\n",
    )
    .unwrap();
    c.test.size = 10;
    if let crate::readout::ReadoutConfig::Mlp(m) = &mut c.readout {
        m.epochs = 10;
    }
    assert!(!c.to_toml().contains("first_reaching"));
    let plain = Learner::run(&c, &mut ()).unwrap();
    assert!(plain.held_out.as_ref().unwrap().first_reaching.is_none());
    assert!(!serde_json::to_string(&plain).unwrap().contains("first_reaching"));
    // A threshold the run reaches: its best test.
    let t = plain.max_goal_reach();
    assert!(t > 0.0, "the test needs a run that reaches some goal");
    c.test.held_out.as_mut().unwrap().first_reaching = Some(t);
    let with = Learner::run(&c, &mut ()).unwrap();
    assert_eq!(plain.without_timing().episodes, with.without_timing().episodes);
    let h = with.held_out.clone().unwrap();
    let f = h.first_reaching.clone().expect("reached");
    let first = with
        .episodes
        .iter()
        .find(|e| e.test.goal_reach_pct >= t)
        .unwrap()
        .episode;
    assert_eq!((f.threshold, f.episode), (t, first));
    // The best-episode record is untouched by it.
    let ph = plain.held_out.unwrap();
    assert_eq!(
        (ph.best_episode, &ph.best, &ph.last),
        (h.best_episode, &h.best, &h.last)
    );
    // At the first of the best episodes the two policies are one.
    if f.episode == h.best_episode {
        assert_eq!(f.held_out, h.best);
    }
    // A threshold no episode reaches records nothing.
    c.test.held_out.as_mut().unwrap().first_reaching = Some(100.0);
    if with.max_goal_reach() < 100.0 {
        assert!(
            Learner::run(&c, &mut ())
                .unwrap()
                .held_out
                .unwrap()
                .first_reaching
                .is_none()
        );
    }
    c.test.held_out.as_mut().unwrap().first_reaching = Some(0.0);
    assert!(c.validate().unwrap_err().to_string().contains("first_reaching"));
}

/// `test.best_tie = "last"` moves the held-out evaluation to the last episode at
/// the best test score and leaves training bit for bit alone; at its default it
/// is absent from the serialised config (no cell re-keyed).
#[test]
fn the_best_tie_rule_picks_the_last_equal_episode_and_changes_no_training() {
    let mut c = RunConfig::from_toml(
        "delay = 1\nepisodes = 12\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"augmented_state\"\n[test.held_out]\nsize = 40\nseed = 7\n",
    )
    .unwrap();
    c.test.size = 10;
    if let crate::readout::ReadoutConfig::Mlp(m) = &mut c.readout {
        m.epochs = 10;
    }
    assert!(!c.to_toml().contains("best_tie"));
    let first = Learner::run(&c, &mut ()).unwrap();
    c.test.best_tie = crate::config::BestTie::Last;
    assert!(c.to_toml().contains("best_tie = \"last\""));
    let last = Learner::run(&c, &mut ()).unwrap();
    assert_eq!(first.without_timing().episodes, last.without_timing().episodes);
    let max = first.max_goal_reach();
    let at_max: Vec<usize> = first
        .episodes
        .iter()
        .filter(|e| e.test.goal_reach_pct == max)
        .map(|e| e.episode)
        .collect();
    assert!(at_max.len() >= 2, "the test needs a tie at the best score: {at_max:?}");
    assert_eq!(first.held_out.unwrap().best_episode, at_max[0]);
    assert_eq!(last.held_out.unwrap().best_episode, *at_max.last().unwrap());
}

/// The test rollout steps its episodes as one batch and drops the finished ones;
/// each episode must come out as if it ran alone (the readout's and the memory's
/// rows never mix), bitwise, for every memory and readout kind.
#[test]
fn a_test_episode_does_not_depend_on_the_others_in_its_batch() {
    let memories = [
        "kind = \"reservoir\"\nwashout = 1",
        "kind = \"reservoir\"\nwashout = 1\naction_feedback = true",
        "kind = \"delay_line\"",
        "kind = \"augmented_state\"",
    ];
    let readouts = [
        "kind = \"mlp\"",
        "kind = \"mlp\"\nprecision = \"f64\"",
        "kind = \"ridge\"",
    ];
    for memory in memories {
        for readout in readouts {
            let mut c = RunConfig::from_toml(&format!(
                "delay = 2\nepisodes = 3\n[plant]\nkind = \"cartpole\"\n[memory]\n{memory}\n[readout]\n{readout}\n"
            ))
            .unwrap();
            c.test.size = 40;
            if let crate::readout::ReadoutConfig::Mlp(m) = &mut c.readout {
                m.epochs = 30;
            }
            let mut learner = Learner::new(&c).unwrap();
            for e in 1..=3 {
                learner.episode(e).unwrap();
            }
            let (mut policy, tests, config) = learner.policy();
            let together = evaluate(&mut policy, tests, &config.costs);
            let (mut goal, mut failure, mut cost, mut length) = (0.0, 0.0, 0.0, 0.0);
            for start in &tests.starts {
                let alone = TestSet {
                    starts: vec![start.clone()],
                };
                let r = evaluate(&mut policy, &alone, &config.costs);
                goal += r.goal_reach_pct / 100.0;
                failure += r.failure_pct / 100.0;
                cost += r.mean_cost;
                length += r.mean_length;
            }
            let n = tests.starts.len() as f64;
            let what = format!("{memory} / {readout}");
            assert_eq!(together.goal_reach_pct, 100.0 * goal / n, "{what}");
            assert_eq!(together.failure_pct, 100.0 * failure / n, "{what}");
            assert_eq!(together.mean_cost.to_bits(), (cost / n).to_bits(), "{what}");
            assert_eq!(together.mean_length, length / n, "{what}");
            assert!(
                together.mean_length < config.cycles() as f64,
                "{what}: some episodes end early"
            );
        }
    }
}

#[test]
fn action_gap_is_the_mean_spread_of_the_q_values_over_the_batch() {
    let config = RunConfig::from_toml(
        "delay = 1\nepisodes = 2\n[plant]\nkind = \"cartpole\"\n[memory]\nkind = \"augmented_state\"\n\
         [readout]\nkind = \"mlp\"\nepochs = 5\n",
    )
    .unwrap();
    let mut learner = Learner::new(&config).unwrap();
    for e in 1..=2 {
        learner.episode(e).unwrap();
    }
    let (gap, size) = learner.action_gap();
    // The same from one batched evaluation of every pattern's state.
    let f = learner.memory.feature_dim();
    let states: Vec<f64> = learner
        .patterns
        .iter()
        .flat_map(|&(r, _)| learner.rows[r * f..(r + 1) * f].to_vec())
        .collect();
    let mut q = vec![0.0; learner.patterns.len() * 2];
    learner.readout.q_values(&states, &mut q);
    let n = learner.patterns.len() as f64;
    let want_gap = q.chunks(2).map(|p| (p[0] - p[1]).abs()).sum::<f64>() / n;
    let want_size = q.chunks(2).map(|p| (p[0].abs() + p[1].abs()) / 2.0).sum::<f64>() / n;
    assert!((gap - want_gap).abs() < 1e-12 && (size - want_size).abs() < 1e-12);
    assert!(gap > 0.0 && size > 0.0);
}

/// Every stored pattern (z_t, a_t, c_t, z_{t+1}) of a delayed episode must be what
/// the delayed plant did: replaying the stored actions through a fresh delayed plant
/// from the stored first state gives the stored next states, costs and terminal
/// flags, and the actions in flight recorded in z_{t+1} are the queue's. Run at
/// d = 1 and 3 with the augmented state, whose features expose both the state and
/// the pending actions, and at d = 2 with the delay line, under each reading of the
/// queue's start.
#[test]
fn delayed_episodes_are_stored_as_the_plant_ran_them() {
    use crate::plant::QueueStart;
    for queue in [QueueStart::NullAction, QueueStart::Wait, QueueStart::FirstChoice] {
        for (delay, memory) in [(1, "augmented_state"), (3, "augmented_state"), (2, "delay_line")] {
            let mut config = RunConfig::from_toml(&format!(
                "delay = {delay}\nepisodes = 3\nepsilon = 0.5\n[plant]\nkind = \"cartpole\"\n\
                 [memory]\nkind = \"{memory}\"\n[readout]\nkind = \"mlp\"\nepochs = 5\n"
            ))
            .unwrap();
            config.delay_queue = queue;
            let what = format!("{queue:?}, d = {delay}, {memory}");
            let mut learner = Learner::new(&config).unwrap();
            for episode in 1..=3 {
                learner.episode(episode).unwrap();
            }
            let (n, f) = (learner.plant.state_dim(), learner.memory.feature_dim());
            let scale = learner.plant.input_scale().to_vec();
            let actions = learner.plant.actions().to_vec();
            let row = |i: usize| &learner.rows[i * f..(i + 1) * f];
            // A pattern whose row does not follow the previous one's starts an episode
            // (the washout is 0, and each episode also stores its final next state).
            let mut env = config.episode().env(learner.plant.clone());
            let mut episodes = 0;
            let mut waited = 0;
            for (k, &(r, a)) in learner.patterns.iter().enumerate() {
                if k == 0 || learner.patterns[k - 1].0 + 1 != r {
                    let s0: Vec<f64> = row(r)[..n].iter().zip(&scale).map(|(x, s)| x / s).collect();
                    env.reset(&s0);
                    episodes += 1;
                }
                let before = env.state().to_vec();
                let tr = env.step(actions[a]);
                if tr.applied_force.is_none() {
                    waited += 1;
                    assert_eq!(env.state(), &before[..], "{what}: the plant stood still");
                }
                let next = row(r + 1);
                for (j, (&x, &s)) in env.state().iter().zip(&scale).enumerate() {
                    assert!(
                        (next[j] - x * s).abs() <= 1e-12 * (1.0 + x.abs()),
                        "{what}, pattern {k}: z_(t+1) is not the state the plant reached"
                    );
                }
                if memory == "augmented_state" {
                    let mut in_flight: Vec<f64> = env
                        .delay()
                        .pending()
                        .collect::<Vec<_>>()
                        .iter()
                        .rev()
                        .map(|p| p / learner.max_force)
                        .collect();
                    // A waiting queue not yet full: the empty slots hold the null action.
                    in_flight.resize(delay, config.null_action);
                    assert_eq!(
                        &next[n..],
                        &in_flight[..],
                        "{what}: z_(t+1) holds the actions in flight"
                    );
                }
                assert_eq!(learner.costs[k], config.costs.of(tr.region), "pattern {k}");
                assert_eq!(learner.terminal[k], tr.region.is_terminal(), "pattern {k}");
            }
            assert_eq!(episodes, 3, "{what}: three episodes");
            let expect_wait = if queue == QueueStart::Wait { 3 * delay } else { 0 };
            assert_eq!(waited, expect_wait, "{what}: d waiting cycles per episode");
        }
    }
}

fn config(text: &str) -> RunConfig {
    let mut c = RunConfig::from_toml(&format!("{text}\n[plant]\nkind = \"cartpole\"\n")).unwrap();
    c.test.size = 20;
    if let crate::readout::ReadoutConfig::Mlp(m) = &mut c.readout {
        m.epochs = 5;
    }
    c
}

/// Hint-to-goal patterns for every memory: as many as asked (one per action for
/// each state), at the head of the batch, terminal with cost 0 so that their
/// target is 0, their states inside the goal, and the features what the memory
/// holds for that state held still.
#[test]
fn hint_patterns_lie_in_the_goal_with_target_zero_for_every_action_and_memory() {
    let memories = [
        "kind = \"reservoir\"\nwashout = 1",
        "kind = \"reservoir\"\nwashout = 1\naction_feedback = true",
        "kind = \"delay_line\"",
        "kind = \"delay_line\"\nlength = 0",
        "kind = \"augmented_state\"",
    ];
    for memory in memories {
        let mut c = config(&format!(
            "delay = 3\nepisodes = 2\n[memory]\n{memory}\n[hint_to_goal]\nstates = 12\n"
        ));
        let mut learner = Learner::new(&c).unwrap();
        let (n, f, na) = (learner.plant.state_dim(), learner.memory.feature_dim(), 2);
        assert_eq!((learner.hints, learner.patterns.len()), (24, 24), "{memory}");
        assert_eq!(learner.rows.len(), 12 * f, "{memory}: one feature row per hint state");
        for (k, &(row, a)) in learner.patterns.iter().enumerate() {
            assert_eq!((row, a), (k / na, k % na), "{memory}: every action of every state");
            assert!(learner.terminal[k] && learner.costs[k] == 0.0, "{memory}");
        }
        let k = learner.memory.hint_actions();
        let h = c.hint_to_goal.clone().unwrap();
        let (raw, scaled, actions) = hint_draws(&learner.plant, &h, c.seed, k, learner.max_force);
        for i in 0..12 {
            let (s, u) = (&raw[i * n..(i + 1) * n], &scaled[i * n..(i + 1) * n]);
            let z = &learner.rows[i * f..(i + 1) * f];
            assert_eq!(learner.plant.region(s), Region::Goal, "{memory}: {s:?}");
            assert!(s[1].abs() <= 1.0 && s[3].abs() <= 1.0, "{memory}: ±1 (rad|m)/s");
            let a = &actions[i * k..(i + 1) * k];
            match learner.memory.reservoir() {
                None if memory.contains("delay_line") => {
                    assert!(z.chunks(n).all(|c| c == u), "{memory}: the state repeated")
                }
                None => {
                    assert_eq!(
                        (&z[..n], &z[n..]),
                        (u, a),
                        "{memory}: the state and the forces in flight"
                    );
                    assert!(a.len() == 3 && a.iter().all(|x| x.abs() == 1.0), "{memory}");
                }
                Some(r) => {
                    // The reservoir run from an episode's start on the input held for
                    // the episode's 200 cycles (with feedback, the first input carries
                    // the null action), and then settled: one more step barely moves it.
                    let held: Vec<f64> = u.iter().chain(a).copied().collect();
                    let first: Vec<f64> = u.iter().copied().chain(a.iter().map(|_| 0.0)).collect();
                    let inputs: Vec<f64> = first
                        .iter()
                        .chain(held.iter().cycle().take(199 * held.len()))
                        .copied()
                        .collect();
                    let run = r.run(&inputs);
                    let last = &run[run.len() - f..];
                    assert!(z.iter().zip(last).all(|(x, y)| (x - y).abs() < 1e-12), "{memory}");
                    let again = r.run(&inputs.iter().chain(&held).copied().collect::<Vec<_>>());
                    let moved = again[again.len() - f..]
                        .iter()
                        .zip(z)
                        .map(|(x, y)| (x - y).abs())
                        .fold(0.0, f64::max);
                    assert!(moved < 1e-9, "{memory}: settled, moved {moved:e}");
                }
            }
        }
        // The targets of the hint patterns stay 0 after learning has begun.
        for e in 1..=2 {
            learner.episode(e).unwrap();
        }
        let targets = learner.targets();
        assert!(targets[..24].iter().all(|&t| t == 0.0), "{memory}");
        assert!(
            targets[24..].iter().any(|&t| t != 0.0),
            "{memory}: real patterns follow"
        );
        assert_eq!(learner.batch_size(), learner.patterns.len() - 24);
        // Without the option, no hint pattern and the same serialised config as before.
        c.hint_to_goal = None;
        assert_eq!(Learner::new(&c).unwrap().patterns.len(), 0);
    }
}

/// Under a non-terminal goal a cycle inside the goal costs the goal cost and ends
/// nothing; only a failure is terminal. The test metric is the share of starts
/// inside the goal at the last cycle, beside the share that entered it and the
/// share of cycles spent inside, each checked start by start against its trace.
#[test]
fn a_non_terminal_goal_costs_nothing_ends_nothing_and_is_judged_at_the_end() {
    let mut c =
        config("episodes = 4\nepsilon = 0.3\ngoal = \"non_terminal\"\n[memory]\nkind = \"delay_line\"\nlength = 0\n");
    // A goal wide enough that training and tests pass through it.
    if let Plant::CartPole(p) = &mut c.plant {
        p.goal_theta = 0.2;
        p.goal_x = 1.0;
    }
    let mut learner = Learner::new(&c).unwrap();
    for e in 1..=4 {
        learner.episode(e).unwrap();
    }
    let (n, f) = (learner.plant.state_dim(), learner.memory.feature_dim());
    let scale = learner.plant.input_scale().to_vec();
    let mut inside = 0;
    for (k, &(r, _)) in learner.patterns.iter().enumerate() {
        let next: Vec<f64> = learner.rows[(r + 1) * f..(r + 1) * f + n]
            .iter()
            .zip(&scale)
            .map(|(x, s)| x / s)
            .collect();
        match learner.plant.region(&next) {
            Region::Goal => {
                inside += 1;
                assert!(!learner.terminal[k] && learner.costs[k] == c.costs.goal, "pattern {k}");
            }
            Region::Failure => assert!(learner.terminal[k] && learner.costs[k] == c.costs.failure),
            Region::Working => assert!(!learner.terminal[k] && learner.costs[k] == c.costs.step),
        }
    }
    assert!(inside > 0, "training passed through the goal");
    let decisions = c.episode().decisions() as f64;
    let (mut at_end, mut entered) = (0, 0);
    for i in 0..c.test.size {
        let t = learner.trace(i);
        let alone = TestSet {
            starts: vec![learner.test_set.starts[i].clone()],
        };
        let r = learner.evaluate_on(&alone);
        let in_goal = t.states[1..]
            .iter()
            .filter(|s| learner.plant.region(s) == Region::Goal)
            .count();
        let end = t.end == Region::Goal;
        assert_eq!(r.goal_reach_pct, if end { 100.0 } else { 0.0 }, "start {i}");
        assert_eq!(r.entered_goal_pct, Some(if in_goal > 0 { 100.0 } else { 0.0 }));
        assert_eq!(r.goal_time_pct, Some(100.0 * in_goal as f64 / decisions), "start {i}");
        assert!(t.end == Region::Failure || t.chosen_force.len() == decisions as usize);
        at_end += usize::from(end);
        entered += usize::from(in_goal > 0);
    }
    let all = learner.test();
    let size = c.test.size as f64;
    assert_eq!(all.goal_reach_pct, 100.0 * at_end as f64 / size);
    assert_eq!(all.entered_goal_pct, Some(100.0 * entered as f64 / size));
    assert!(entered > 0, "some test runs enter the goal");
    // Under the thesis' reading the new fields stay out of the record.
    c.goal = crate::plant::GoalReading::Terminal;
    let r = Learner::new(&c).unwrap().test();
    assert_eq!((r.entered_goal_pct, r.goal_time_pct), (None, None));
    assert!(!serde_json::to_string(&r).unwrap().contains("goal_time"));
}

/// The second test set: its starts are drawn from its own box, every episode
/// records the policy on it with its own episode length, and it changes nothing
/// else the run records.
#[test]
fn a_second_test_runs_after_every_episode_on_its_own_starts_and_length() {
    let mut c = config("episodes = 3\n[memory]\nkind = \"delay_line\"\nlength = 0\n");
    let plain = Learner::run(&c, &mut ()).unwrap();
    c.test.second = Some(crate::config::SecondTestConfig {
        size: 4,
        seed: 77,
        cycles: 30,
        start_box: vec![[-0.5, 0.5], [0.0, 0.0], [-1.0, 1.0], [0.0, 0.0]],
    });
    c.validate().unwrap();
    let with = Learner::run(&c, &mut ()).unwrap();
    let strip = |r: &RunRecord| {
        let mut r = r.without_timing();
        r.episodes.iter_mut().for_each(|e| e.second_test = None);
        r
    };
    assert_eq!(strip(&plain), strip(&with), "the first test and training are untouched");
    assert!(plain.episodes.iter().all(|e| e.second_test.is_none()));
    let starts = TestSet::draw_box(&c.plant, &c.test.second.as_ref().unwrap().start_box, 4, 77);
    assert!(
        starts
            .starts
            .iter()
            .all(|s| s[0].abs() <= 0.5 && s[2].abs() <= 1.0 && s[1] == 0.0)
    );
    assert!(
        starts.starts.iter().any(|s| s[2].abs() > 0.5),
        "x beyond the training box"
    );
    for e in &with.episodes {
        let r = e.second_test.expect("asked for");
        assert!(r.mean_length <= 30.0 && r.mean_length >= 1.0);
    }
    // The last episode's entry is the final policy on those starts, 30 cycles each.
    let mut learner = Learner::new(&c).unwrap();
    for e in 1..=3 {
        learner.episode(e).unwrap();
    }
    let (mut policy, _, config) = learner.policy();
    policy.episode.cycles = 30;
    let direct = evaluate(&mut policy, &starts, &config.costs);
    assert_eq!(with.episodes[2].second_test, Some(direct));
    // A box of the wrong dimension is refused, naming the field.
    c.test.second.as_mut().unwrap().start_box.pop();
    let e = c.validate().unwrap_err().to_string();
    assert!(e.contains("test.second.start_box") && e.contains("4 intervals"), "{e}");
}
