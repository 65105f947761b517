//! The declared file as serde reads it: the top-level tables of an experiment TOML
//! with their spans, before any validation. Validation and expansion live in the
//! modules beside it; nothing here knows what a run config means.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};
use toml::{Spanned, Table};

use super::capacity::{CapacityDecl, ReservoirDecl};
use super::probes::{MemoryDecl, ProbeDecl};
use super::space::ParameterDecl;
use esfq::esn::ReservoirParams;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct FileDecl {
    pub(super) description: String,
    /// Draw every run seed as this other experiment's cell of the same learner, delay
    /// and seed index would (`seeds_from`), so that its cells pair seed by seed with
    /// that experiment's committed cells (the ablation against the second reading).
    pub(super) seeds_from: Option<String>,
    pub(super) base: Option<Spanned<Table>>,
    #[serde(default)]
    pub(super) learner: Vec<Spanned<Table>>,
    #[serde(default)]
    pub(super) matrix: Vec<MatrixDecl>,
    #[serde(default)]
    pub(super) profile: BTreeMap<String, Spanned<ProfileDecl>>,
    pub(super) search: Option<SearchDecl>,
    #[serde(default)]
    pub(super) parameter: Vec<Spanned<ParameterDecl>>,
    /// One-at-a-time factors (`factors.rs`).
    #[serde(default)]
    pub(super) factor: Table,
    /// A memory-capacity experiment's protocol (`capacity.rs`).
    pub(super) capacity: Option<CapacityDecl>,
    /// Its reservoirs.
    #[serde(default)]
    pub(super) reservoir: Vec<ReservoirDecl>,
    /// A task-probe experiment's protocol (`probes.rs`).
    pub(super) probe: Option<ProbeDecl>,
    /// Its memories.
    #[serde(default)]
    pub(super) memory: Vec<MemoryDecl>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SearchDecl {
    /// Another search experiment whose space, objective and profiles this one starts
    /// from (`derived.rs`).
    pub(super) from: Option<String>,
    /// The experiment whose `[factor.*]` tables declare `factors`.
    pub(super) factors_from: Option<String>,
    /// Factors merged into the objective's run config, in order.
    #[serde(default)]
    pub(super) factors: Vec<String>,
    #[serde(default)]
    pub(super) base: Table,
    /// Read as tables: a derived search merges them over its parent's before they
    /// are read as [`SearchProfile`]s.
    #[serde(default)]
    pub(super) profile: BTreeMap<String, Spanned<Table>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ProfileDecl {
    /// Read as signed so that a negative delay gets its own message, not "expected usize".
    pub(super) delays: Vec<i64>,
    pub(super) seeds: u64,
    pub(super) learners: Option<Vec<String>>,
    /// The profile whose adopted search results this profile's searched learners use
    /// (default: this profile), e.g. a full sweep using the default-profile search.
    #[serde(default)]
    pub(super) searched_from: Option<String>,
    #[serde(default)]
    pub(super) set: Table,
    #[serde(default, rename = "override")]
    pub(super) overrides: BTreeMap<String, Table>,
    /// More seeds for some learners at some delays (`[[profile.P.more_seeds]]`): where
    /// outcomes are bimodal, 10 seeds are too few for the learners a verdict rests on.
    #[serde(default)]
    pub(super) more_seeds: Vec<Spanned<MoreSeedsDecl>>,
}

/// `[[profile.P.more_seeds]]`: these learners at these delays run seed indices up to
/// `seeds` − 1, the profile's own seeds among them.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct MoreSeedsDecl {
    pub(super) learners: Vec<String>,
    pub(super) delays: Vec<i64>,
    pub(super) seeds: u64,
}

/// One reservoir matrix to draw (figure 5.3).
#[derive(Debug, Clone, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct MatrixDecl {
    /// Panel name.
    pub name: String,
    /// Seed of the draw.
    pub seed: u64,
    /// Reservoir parameters.
    pub reservoir: ReservoirParams,
}

/// The 1-based line of byte `offset` in `text`, for messages naming a line.
pub(super) fn line_of(text: &str, offset: usize) -> usize {
    text[..offset.min(text.len())].matches('\n').count() + 1
}
