//! What `cargo xtask reproduce <target>` can make: every thesis figure and table,
//! each mapped to the experiments it needs and the tables its figure is drawn from.

/// A reproducible target.
#[derive(Debug, Clone, Copy)]
pub struct Target {
    /// Name on the command line.
    pub name: &'static str,
    /// One line for `cargo xtask list`.
    pub description: &'static str,
    /// Experiments (file stems in `experiments/`) it needs.
    pub experiments: &'static [&'static str],
    /// Tables it writes under `results/<target>/<profile>/`.
    pub tables: &'static [Table],
    /// Targets whose tables its figures also draw (the second reading beside the
    /// literal one): `reproduce` brings them up to date first, in this order.
    pub reads: &'static [&'static str],
}

/// The aggregated tables a target can ask for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Table {
    /// Every (learner, delay, seed, episode) row.
    Episodes,
    /// Per (learner, delay, seed): max goal reach, first episode ≥ 80 %, final goal reach.
    PerSeed,
    /// Per (learner, delay): max, mean and std over seeds of the max goal reach.
    MaxGoalReach,
    /// Per (learner, delay, episode): mean and std over seeds of goal reach.
    LearningCurves,
    /// Per (learner, delay): how many seeds reach 80 % within 120 episodes, and when.
    EpisodesTo80,
    /// Reservoir matrices as (panel, row, col, weight), and their spectra.
    Matrices,
    /// Recorded greedy test runs as (learner, delay, seed, t, series, value).
    Traces,
    /// The declared hyper-parameter search space (Table 5.1).
    SearchSpace,
    /// Every configuration the searches evaluated, and the best per delay (the
    /// search runs first; `crate::hpo`).
    Evaluations,
    /// Per delay: the share of test starts not already lost before the first chosen
    /// action acts, the ceiling of every learner's goal reach.
    UpperBound,
    /// Per delay: what policies that learn nothing (a constant, a random and the null
    /// force) reach on the test set, the floor a learner must clear (`esfq::floor`).
    Floors,
    /// Bootstrap 95 % intervals over seeds of each learner's mean max goal reach and of
    /// its difference to delay-line NFQ and to augmented-state NFQ (`crate::stats`).
    Bootstrap,
    /// For each learner declared with `seeds_of`: the per-seed differences to the
    /// learner whose seeds it runs on, with a paired bootstrap interval
    /// (`crate::stats::paired`).
    PairedDifferences,
    /// For each one-at-a-time factor member (`[factor.*]`): its paired per-seed
    /// differences to its learner under the literal reading, for the best, the final
    /// and the held-out best goal reach (`crate::stats::sensitivity`).
    Sensitivity,
    /// For each learner declared over a grid: every member's mean best test and the
    /// member the tables report under the learner's name
    /// (`crate::aggregate::grid_choice`); nothing where no grid is declared.
    GridChoice,
    /// The ablation of the second reading: per arm, learner and delay, the held-out
    /// mean with its interval, the arm's floor and the difference to the second
    /// reading; and the per-seed pairs the working reading's rule reads
    /// (`crate::ablation`; reads fig 5.7's and second-reading's tables).
    Ablation,
    /// The first page's numbers: the headline learners' held-out means at d = 0–10
    /// under the reading the write-up answers with and the literal one, and their
    /// bounds (`crate::headline`; reads the two readings' tables).
    Headline,
    /// The decoupling experiment: per learner on the reservoir chosen by probe and
    /// delay, its held-out mean, the paired difference to working-reading's
    /// augmented-state NFQ and the difference to its default feedback reservoir, with
    /// intervals, and the reservoir's memory (`crate::decoupling`).
    Decoupling,
    /// Per declared reservoir: its short-term memory capacity over draws, and MC_k
    /// per delay k (`crate::capacity`; measured when written, not cached).
    MemoryCapacity,
    /// Per declared memory, delay and behaviour seed: the cross-validated R² of
    /// decoding the state, the forces in flight and past states from its features
    /// (`crate::probes`; run when written, not cached).
    Probes,
}

use Table::*;

/// A reading of fig 5.7-5.10's experiment (second-reading, working-reading): their
/// tables under its own ceiling and floors; the episodes stay in the cells.
const READING_TABLES: &[Table] = &[
    PerSeed,
    MaxGoalReach,
    LearningCurves,
    EpisodesTo80,
    UpperBound,
    Floors,
    Bootstrap,
];

/// Every target, in the thesis' order.
pub const TARGETS: &[Target] = &[
    Target {
        name: "fig5.1",
        description: "mountain car: hill, regions and a learned ridge-ESFQ policy's test run",
        experiments: &["ridge-mountain-car"],
        tables: &[Episodes, PerSeed, Traces],
        reads: &[],
    },
    Target {
        name: "fig5.2",
        description: "cart-pole: regions and a trained ESFQ policy's test run",
        experiments: &["cartpole-trajectory"],
        tables: &[Episodes, PerSeed, Traces],
        reads: &[],
    },
    Target {
        name: "fig5.3",
        description: "reservoir weight matrices, 20 units: normal vs orthogonalised",
        experiments: &["reservoir-matrices"],
        tables: &[Matrices],
        reads: &[],
    },
    Target {
        name: "hpo",
        description: "the hyper-parameter search: model-based (SMAC-style) vs random, per delay",
        experiments: &["hpo"],
        tables: &[Evaluations],
        reads: &[],
    },
    Target {
        name: "hpo-working",
        description: "the search of Table 5.1's space under the working reading, d = 1-5, degenerate reservoirs screened out, with fig 5.4-5.6 (not in the thesis)",
        experiments: &["hpo-working"],
        tables: &[Evaluations],
        reads: &[],
    },
    Target {
        name: "hpo-working-extended",
        description: "the working-reading search over our extended space (action feedback, plant state to the readout, washout, N ≤ 500), with fig 5.4-5.6 (not in the thesis)",
        experiments: &["hpo-working-extended"],
        tables: &[Evaluations],
        reads: &[],
    },
    Target {
        name: "fig5.4",
        description: "correlations of the searched hyper-parameters and the delay",
        experiments: &["hpo"],
        tables: &[Evaluations],
        reads: &[],
    },
    Target {
        name: "fig5.5",
        description: "histograms of the searched parameters of successful configurations",
        experiments: &["hpo"],
        tables: &[Evaluations],
        reads: &[],
    },
    Target {
        name: "fig5.6",
        description: "goal reach against each searched parameter",
        experiments: &["hpo"],
        tables: &[Evaluations],
        reads: &[],
    },
    Target {
        name: "tab5.1",
        description: "the hyper-parameter search space",
        experiments: &["hpo"],
        tables: &[SearchSpace],
        reads: &[],
    },
    Target {
        name: "fig5.7",
        description: "maximum goal reach against delay: ESFQ vs delay-line NFQ and baselines",
        experiments: &["esfq-vs-nfq"],
        tables: &[Episodes, PerSeed, MaxGoalReach, UpperBound, Floors],
        reads: &[],
    },
    Target {
        name: "fig5.8",
        description: "mean ± std over seeds of the maximum goal reach against delay",
        experiments: &["esfq-vs-nfq"],
        tables: &[Episodes, PerSeed, MaxGoalReach, UpperBound, Floors, Bootstrap],
        reads: &[],
    },
    Target {
        name: "fig5.9",
        description: "learning curves at delay 27, mean ± std over seeds",
        experiments: &["esfq-vs-nfq"],
        tables: &[Episodes, LearningCurves, UpperBound],
        reads: &[],
    },
    Target {
        name: "fig5.10",
        description: "episodes to reach 80 % goal reach against delay",
        experiments: &["esfq-vs-nfq"],
        tables: &[Episodes, PerSeed, EpisodesTo80, Floors],
        reads: &[],
    },
    Target {
        name: "fig5.11",
        description: "ridge ESFQ on the mountain car, delay 2 (thesis 5.5.1)",
        experiments: &["ridge-mountain-car"],
        tables: &[Episodes, PerSeed, LearningCurves, EpisodesTo80, Traces, Floors],
        reads: &[],
    },
    Target {
        name: "ridge-pendulum",
        description: "ridge vs MLP readout on the cart-pole (thesis 5.5.2)",
        experiments: &["ridge-pendulum"],
        tables: &[Episodes, PerSeed, MaxGoalReach, LearningCurves, GridChoice],
        reads: &[],
    },
    Target {
        name: "large-reservoir",
        description: "ridge readout on reservoirs of 20-5000 units (thesis 5.5.3)",
        experiments: &["large-reservoir"],
        tables: &[Episodes, PerSeed, MaxGoalReach, LearningCurves, GridChoice],
        reads: &[],
    },
    Target {
        name: "input-scaling",
        description: "ESFQ against the input scaling of W_in (not in the thesis)",
        experiments: &["input-scaling"],
        tables: &[Episodes, PerSeed, MaxGoalReach, LearningCurves],
        reads: &[],
    },
    Target {
        name: "narrow-starts",
        description: "ESFQ vs NFQ from near-upright starts, where no start is lost during the delay",
        experiments: &["narrow-starts"],
        tables: &[Episodes, PerSeed, MaxGoalReach, UpperBound, Floors, Bootstrap],
        reads: &[],
    },
    Target {
        name: "nfq-sanity",
        description: "memoryless NFQ and ESFQ on the undelayed cart-pole: do the learners learn at all? (not in the thesis)",
        experiments: &["nfq-sanity"],
        tables: &[
            Episodes,
            PerSeed,
            MaxGoalReach,
            LearningCurves,
            PairedDifferences,
            Floors,
        ],
        reads: &[],
    },
    Target {
        name: "exploration",
        description: "augmented-state NFQ with and without epsilon-greedy exploration (not in the thesis)",
        experiments: &["exploration"],
        tables: &[Episodes, PerSeed, MaxGoalReach, LearningCurves],
        reads: &[],
    },
    Target {
        name: "precision",
        description: "the MLP readout's f32 kernel against its f64 reference path (not in the thesis)",
        experiments: &["precision"],
        tables: &[Episodes, PerSeed, MaxGoalReach, LearningCurves, PairedDifferences],
        reads: &[],
    },
    Target {
        name: "memory-capacity",
        description: "short-term memory capacity of the default, searched and varied reservoirs (Jaeger 2001; not in the thesis)",
        experiments: &["memory-capacity"],
        tables: &[MemoryCapacity],
        reads: &[],
    },
    Target {
        name: "probes",
        description: "what each memory's features hold of the delayed plant's hidden state: linear decoders' R² (not in the thesis)",
        experiments: &["probes"],
        tables: &[Probes],
        // The learned behaviour's runs are fig 5.7's cells.
        reads: &["fig5.7"],
    },
    Target {
        name: "probe-choice",
        description: "a reservoir chosen by probe before any learning run: the smallest of a grid that holds every force in flight, d = 1-5 (not in the thesis)",
        experiments: &["probe-choice"],
        tables: &[Probes],
        reads: &[],
    },
    Target {
        name: "nfq-reference",
        description: "CLSquare's NFQ cart-pole demo as its public configuration allows (hint-to-goal, goal not terminal; not in the thesis)",
        experiments: &["nfq-reference"],
        tables: &[Episodes, PerSeed, MaxGoalReach, LearningCurves, EpisodesTo80, Floors],
        reads: &[],
    },
    Target {
        name: "sensitivity",
        description: "each reading the thesis leaves open, one factor at a time, against the literal one (not in the thesis)",
        experiments: &["sensitivity"],
        tables: &[Episodes, PerSeed, MaxGoalReach, Sensitivity],
        reads: &[],
    },
    Target {
        name: "second-reading",
        description: "fig 5.7-5.10 under the readings the sensitivity study's rule picked, beside the literal reading (not in the thesis)",
        experiments: &["second-reading"],
        // The delay queue's reading moves the ceiling and floors: its own.
        tables: READING_TABLES,
        reads: &["fig5.7", "fig5.8"],
    },
    Target {
        name: "working-reading",
        description: "fig 5.7-5.10 under the working reading the ablation's rule picked (queue filled with the first choice, fresh MLP weights each Q iteration), beside the literal reading (not in the thesis)",
        experiments: &["working-reading"],
        tables: READING_TABLES,
        reads: &["fig5.7", "fig5.8"],
    },
    Target {
        name: "probe-chosen",
        description: "ESFQ on the reservoir chosen by probe vs augmented-state NFQ under the working reading, d = 0-5: memory-bound or learner-bound? (not in the thesis)",
        experiments: &["probe-chosen"],
        tables: &[PerSeed, MaxGoalReach, LearningCurves, Decoupling],
        reads: &["fig5.7", "fig5.8", "working-reading"],
    },
    Target {
        name: "literal-audit-confirm",
        description: "the literal-path audit's three leads on 20 new seeds, declared before they ran (not in the thesis)",
        experiments: &["literal-audit-confirm"],
        tables: &[Episodes, PerSeed, MaxGoalReach, Sensitivity],
        reads: &[],
    },
    Target {
        name: "ablation",
        description: "the second reading's factors, one removed at a time, and mlp-reinit alone: held-out means at d = 0-3 (not in the thesis)",
        experiments: &["ablation"],
        tables: &[PerSeed, MaxGoalReach, Ablation],
        reads: &["fig5.7", "fig5.8", "second-reading"],
    },
    Target {
        name: "headline",
        description: "the first page's figure: held-out goal reach at d = 0-10 of the thesis' ESFQ, ESFQ with the force fed back and both NFQs, under the reading the write-up answers with and the literal one (not in the thesis)",
        experiments: &[],
        tables: &[Headline],
        reads: &["fig5.7", "fig5.8", crate::headline::READING],
    },
    Target {
        name: "literal-audit",
        description: "augmented-state NFQ at d = 1: each place setup.md leaves to the implementer of the literal MLP path, one at a time (not in the thesis)",
        experiments: &["literal-audit"],
        tables: &[Episodes, PerSeed, MaxGoalReach, Sensitivity],
        reads: &[],
    },
];

/// The tables of a declared experiment run as a target of its own name.
pub const GENERIC_TABLES: &[Table] = &[Episodes, PerSeed, MaxGoalReach, LearningCurves, Bootstrap, GridChoice];

/// A declared learning experiment that is no thesis target, as a target of its own
/// name (`cargo xtask reproduce my-study`): the generic tables, a summary, and the
/// generic figures (goal reach against delay, learning curves). The strings live as
/// long as the run.
pub fn generic(name: &str, description: &str) -> Target {
    let name: &'static str = Box::leak(name.to_string().into_boxed_str());
    Target {
        name,
        description: Box::leak(description.to_string().into_boxed_str()),
        experiments: Box::leak(vec![name].into_boxed_slice()),
        tables: GENERIC_TABLES,
        reads: &[],
    }
}

/// Whether `target` is a declared experiment run under its own name.
pub fn is_generic(target: &Target) -> bool {
    target.tables == GENERIC_TABLES && target.experiments == [target.name]
}

/// The target names, for error messages.
pub fn names() -> String {
    let mut n: Vec<&str> = TARGETS.iter().map(|t| t.name).collect();
    n.push("all");
    n.join(", ")
}

/// Look a target up, after the targets it reads (`Target::reads`); `all` is every
/// target, in an order where every target comes after those it reads.
pub fn resolve(name: &str) -> anyhow::Result<Vec<Target>> {
    if name == "all" {
        return Ok(TARGETS.to_vec());
    }
    let find = |n: &str| {
        TARGETS
            .iter()
            .find(|t| t.name == n)
            .copied()
            .ok_or_else(|| anyhow::anyhow!("unknown target `{n}` (allowed: {})", names()))
    };
    let target = find(name)?;
    let mut out = target
        .reads
        .iter()
        .map(|r| find(r))
        .collect::<anyhow::Result<Vec<_>>>()?;
    out.push(target);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_target_comes_after_the_targets_it_reads_and_resolves_after_them() {
        for (i, t) in TARGETS.iter().enumerate() {
            for r in t.reads {
                let at = TARGETS.iter().position(|u| u.name == *r);
                assert!(
                    at.is_some_and(|at| at < i),
                    "{} reads {r}, which must be listed before it",
                    t.name
                );
            }
        }
        let names: Vec<&str> = resolve("second-reading").unwrap().iter().map(|t| t.name).collect();
        assert_eq!(names, ["fig5.7", "fig5.8", "second-reading"]);
        let one: Vec<&str> = resolve("fig5.8").unwrap().iter().map(|t| t.name).collect();
        assert_eq!(one, ["fig5.8"]);
    }
}
