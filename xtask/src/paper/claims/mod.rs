//! The claims table (spec §8): one function per thesis claim, each beside its rule,
//! listed once in [`CLAIMS`], which the table, the `{{verdict …}}` placeholder and the
//! tests iterate. A claim reads the result tables through [`Results`] and states what
//! they say; it knows nothing of the template syntax or of how the tables were made.
//!
//! Adding a claim is one function in the module of its figure and one line in
//! [`CLAIMS`]. The thesis' numbers in a claim are quoted from the thesis (they are its
//! claims); ours come only from the tables (tested by replacing every result with a
//! sentinel and checking that every "ours" cell follows).

mod best_run;
mod delay27;
mod learning_speed;
mod mean_over_seeds;
mod mountain_car;
mod readouts;
mod reference;
mod search;

use anyhow::{Result, anyhow, bail};

use super::Results;
use super::profiles::Profiles;
use super::tables::Tab;

/// Which ESFQ learners an ESFQ claim is judged on: every such claim has two verdict
/// columns. The thesis' architecture feeds the reservoir the plant state alone and
/// reads the Q-function from reservoir features (its Fig 4.2: the action enters the
/// readout only); our extensions feed it the chosen force as well
/// (`esfq-action-feedback`) or hand the readout the plant state beside the reservoir
/// (the `esfq-extended` learners), which the thesis excludes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Architecture {
    Thesis,
    Extensions,
}

impl Architecture {
    /// The learners a claim's verdict reads; the experiment need not run all of them.
    pub(super) fn learners(self) -> &'static [&'static str] {
        match self {
            Architecture::Thesis => &["esfq", "esfq-searched", "esfq-washout-1"],
            Architecture::Extensions => &["esfq-action-feedback", "esfq-extended", "esfq-extended-action-feedback"],
        }
    }

    /// Fig 5.10's: its rule read `esfq` alone until a review widened it, after the
    /// second reading's numbers were known; the set from before is the official one
    /// (issue 38), and the extensions' column reads ours.
    pub(super) fn fig5_10_learners(self) -> &'static [&'static str] {
        match self {
            Architecture::Thesis => &["esfq"],
            Architecture::Extensions => self.learners(),
        }
    }

    /// The set as a rule's text names it.
    pub(super) fn text(self) -> &'static str {
        match self {
            Architecture::Thesis => {
                "the thesis' architecture (`esfq`, `esfq-searched`, `esfq-washout-1`: the reservoir fed the plant state, the Q-function on reservoir features)"
            }
            Architecture::Extensions => {
                "our extensions (`esfq-action-feedback`: the chosen force fed into the reservoir; `esfq-extended`, `esfq-extended-action-feedback`: the readout also sees the plant state)"
            }
        }
    }

    /// A column heading.
    pub(super) fn heading(self) -> &'static str {
        match self {
            Architecture::Thesis => "verdict: thesis' architecture",
            Architecture::Extensions => "verdict: our extensions",
        }
    }
}

/// How a claim fared.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    Confirmed,
    Partly,
    NotReproduced,
    NotTestable,
}

impl Verdict {
    const ALL: [Verdict; 4] = [
        Verdict::Confirmed,
        Verdict::Partly,
        Verdict::NotReproduced,
        Verdict::NotTestable,
    ];

    fn text(self) -> &'static str {
        match self {
            Verdict::Confirmed => "confirmed",
            Verdict::Partly => "partly",
            Verdict::NotReproduced => "not reproduced",
            Verdict::NotTestable => "not testable",
        }
    }
}

/// One row of the claims table.
pub struct Claim {
    /// Whether the verdict depends on the ESFQ learners it reads ([`Architecture`]).
    pub by_architecture: bool,
    /// With `by_architecture`, the claim judged on [`Architecture::Extensions`]: its
    /// verdict and "ours" (the rest of the row is the thesis' architecture's).
    pub extended: Option<(Verdict, String)>,
    /// Short name for `{{verdict ID …}}`.
    pub id: &'static str,
    /// The profile its numbers come from.
    pub profile: String,
    pub section: &'static str,
    pub claim: &'static str,
    pub thesis: &'static str,
    pub ours: String,
    /// The claims table's "ours" cell where `ours` runs past [`SHORT_WORDS`] words; the
    /// full `ours` stands beside the rule in the rules table.
    pub short: Option<String>,
    pub verdict: Verdict,
    pub why: String,
}

/// A claim's judge: reads the tables `p` names and returns the claim's row, judged
/// on the ESFQ learners of `arch` where it is about ESFQ.
type Judge = fn(&Results, &Profiles, Architecture) -> Result<Claim>;

/// A claim judged on the thesis' architecture, and where that matters on our
/// extensions too.
fn judge_both(judge: Judge, r: &Results, p: &Profiles) -> Result<Claim> {
    let mut c = judge(r, p, Architecture::Thesis)?;
    if c.by_architecture {
        let e = judge(r, p, Architecture::Extensions)?;
        c.extended = Some((e.verdict, e.ours));
    }
    Ok(c)
}

/// The most words an "ours" cell of the claims table may hold (issue 40).
pub const SHORT_WORDS: usize = 25;

impl Claim {
    /// The claims table's "ours" cell.
    pub fn cell(&self) -> &str {
        self.short.as_deref().unwrap_or(&self.ours)
    }
}

/// The second verdict column's cell: the extensions' verdict, or a dash where the
/// claim is not about ESFQ.
fn extended_cell(c: &Claim) -> &'static str {
    c.extended.as_ref().map_or("—", |e| e.0.text())
}

/// Every claim of spec §8, in the order of the claims table.
const CLAIMS: [Judge; 17] = [
    best_run::fig5_7_esfq,
    best_run::fig5_7_nfq,
    mean_over_seeds::fig5_8,
    learning_speed::fig5_10_esfq,
    learning_speed::fig5_10_nfq,
    mountain_car::fig5_11,
    mountain_car::fig5_11_trace,
    readouts::ridge_pendulum,
    readouts::large_reservoir,
    search::fig5_5,
    search::fig5_4,
    search::fig5_6,
    search::fig5_5_ranges,
    delay27::fig5_9,
    delay27::fig5_9_spread,
    best_run::fig5_7_narrow,
    reference::nfq_reference,
];

/// The targets a reading of the thesis' experiment stands in for (`second-reading`):
/// fig 5.7–5.10, the figures of `esfq-vs-nfq.toml`.
pub const READING_TARGETS: [&str; 4] = ["fig5.7", "fig5.8", "fig5.9", "fig5.10"];

/// The claims that read only [`READING_TARGETS`]' tables: those a reading of
/// `esfq-vs-nfq.toml` touches, judged again under it (a test checks each id against
/// the claim its judge returns).
const READING_CLAIMS: [(&str, Judge); 7] = [
    ("fig5.7-esfq", best_run::fig5_7_esfq),
    ("fig5.7-nfq", best_run::fig5_7_nfq),
    ("fig5.8", mean_over_seeds::fig5_8),
    ("fig5.10-esfq", learning_speed::fig5_10_esfq),
    ("fig5.10-nfq", learning_speed::fig5_10_nfq),
    ("fig5.9", delay27::fig5_9),
    ("fig5.9-spread", delay27::fig5_9_spread),
];

/// Every claim of spec §8 measured on the tables `p` names.
pub fn claims(r: &Results, p: &Profiles) -> Result<Vec<Claim>> {
    CLAIMS.iter().map(|judge| judge_both(*judge, r, p)).collect()
}

/// The claims table in Markdown: short "ours" cells; the rules are in [`rules_table`].
pub fn claims_table(r: &Results, p: &Profiles) -> Result<String> {
    let mut s = format!(
        "| where | claim | thesis | ours | profile | {} | {} |\n|---|---|---|---|---|---|---|\n",
        Architecture::Thesis.heading(),
        Architecture::Extensions.heading()
    );
    for c in claims(r, p)? {
        let words = super::first_page::words(c.cell());
        if words > SHORT_WORDS {
            bail!(
                "claim `{}`: its \"ours\" cell has {words} words (at most {SHORT_WORDS}): give it a `short`",
                c.id
            );
        }
        s.push_str(&format!(
            "| {} | {} | {} | {} | `{}` | {} | {} |\n",
            c.section,
            c.claim,
            c.thesis,
            c.cell(),
            c.profile,
            c.verdict.text(),
            extended_cell(&c),
        ));
    }
    Ok(s)
}

/// Every claim's rule, with "ours" in full (and our extensions' where it differs),
/// keyed by the claim's id as `{{verdict ID …}}` names it.
pub fn rules_table(r: &Results, p: &Profiles) -> Result<String> {
    let mut s = String::from("| claim | where | ours, in full | rule |\n|---|---|---|---|\n");
    for c in claims(r, p)? {
        let ext = c
            .extended
            .as_ref()
            .map_or(String::new(), |(_, ours)| format!(" With our extensions: {ours}."));
        s.push_str(&format!(
            "| `{}` | {} | {}.{ext} | {} |\n",
            c.id, c.section, c.ours, c.why
        ));
    }
    Ok(s)
}

/// The claims a reading touches ([`READING_CLAIMS`]), judged on `reading`'s tables in
/// place of fig 5.7–5.10's, beside their verdict under the literal reading, both at
/// `profile`: a Markdown table.
pub fn reading_table(r: &Results, reading: &str, profile: &str) -> Result<String> {
    let p = Profiles::parse(&[profile])?;
    let under = r.under(reading, &READING_TARGETS);
    let mut s = format!(
        "| where | claim | literal reading: thesis' architecture | literal: our extensions | `{reading}`: ours | `{reading}`: thesis' architecture | `{reading}`: our extensions | profile |\n|---|---|---|---|---|---|---|---|\n"
    );
    for (_, judge) in READING_CLAIMS {
        let (l, c) = (judge_both(judge, r, &p)?, judge_both(judge, &under, &p)?);
        s.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} | `{profile}` |\n",
            c.section,
            c.claim,
            l.verdict.text(),
            extended_cell(&l),
            c.ours,
            c.verdict.text(),
            extended_cell(&c)
        ));
    }
    Ok(s)
}

/// One claim's verdict under a reading ([`reading_table`]), for the text.
pub fn reading_verdict(r: &Results, reading: &str, id: &str, profile: &str) -> Result<String> {
    let Some((_, judge)) = READING_CLAIMS.iter().find(|(i, _)| *i == id) else {
        let ids: Vec<&str> = READING_CLAIMS.iter().map(|(i, _)| *i).collect();
        bail!("claim `{id}` is not one a reading touches (those: {})", ids.join(", "));
    };
    let c = judge_both(
        *judge,
        &r.under(reading, &READING_TARGETS),
        &Profiles::parse(&[profile])?,
    )?;
    Ok(format!(
        "**Verdict under `{reading}`: {}.** {} (profile `{profile}`; rule: {}.){}",
        verdicts_text(&c),
        c.ours,
        c.why,
        extended_text(&c)
    ))
}

/// `{{verdict-is …}}` / `{{verdict-under-is …}}` (and their `-ext-` forms, which read
/// the extensions' column): prose that names a verdict in words fails the generation
/// once the claim's verdict is another. `word` is the verdict with hyphens for spaces
/// (`not-reproduced`); `reading` judges it under that reading.
pub fn check_verdict(
    r: &Results,
    reading: Option<&str>,
    id: &str,
    profile: &str,
    word: &str,
    arch: Architecture,
) -> Result<String> {
    let want = word.replace('-', " ");
    if !Verdict::ALL.iter().any(|v| v.text() == want) {
        let words: Vec<String> = Verdict::ALL.iter().map(|v| v.text().replace(' ', "-")).collect();
        bail!("verdict `{word}` is none of {}", words.join(", "));
    }
    let have = judged(r, reading, id, profile, arch)?;
    if have.text() != want {
        bail!(
            "the text says claim `{id}`{} is \"{want}\" ({}), its verdict is \"{}\"",
            reading.map_or(String::new(), |r| format!(" under `{r}`")),
            arch.heading(),
            have.text()
        );
    }
    Ok(String::new())
}

/// A claim's verdict for `arch`, judged on the literal tables or under `reading`.
fn judged(r: &Results, reading: Option<&str>, id: &str, profile: &str, arch: Architecture) -> Result<Verdict> {
    let p = Profiles::parse(&[profile])?;
    let c = match reading {
        Some(reading) => {
            let Some((_, judge)) = READING_CLAIMS.iter().find(|(i, _)| *i == id) else {
                bail!("claim `{id}` is not one a reading touches");
            };
            judge_both(*judge, &r.under(reading, &READING_TARGETS), &p)?
        }
        None => claims(r, &p)?
            .into_iter()
            .find(|c| c.id == id)
            .ok_or_else(|| anyhow!("no claim `{id}`"))?,
    };
    match (arch, &c.extended) {
        (Architecture::Thesis, _) => Ok(c.verdict),
        (Architecture::Extensions, Some((v, _))) => Ok(*v),
        (Architecture::Extensions, None) => bail!("claim `{id}` is not about ESFQ: it has no extensions' verdict"),
    }
}

/// `{{verdict-word …}}`: a claim's verdict as one word group ("not reproduced"), for a
/// table cell; `reading` None judges it on the literal tables.
pub fn verdict_word(r: &Results, reading: Option<&str>, id: &str, profile: &str, arch: Architecture) -> Result<String> {
    Ok(judged(r, reading, id, profile, arch)?.text().to_string())
}

/// One claim's verdict, for the section that discusses it.
pub fn verdict(r: &Results, id: &str, p: &Profiles) -> Result<String> {
    let all = claims(r, p)?;
    let ids: Vec<&str> = all.iter().map(|c| c.id).collect();
    let c = all
        .into_iter()
        .find(|c| c.id == id)
        .ok_or_else(|| anyhow!("no claim `{id}` (claims: {})", ids.join(", ")))?;
    Ok(format!(
        "**Verdict: {}.** {} (profile `{}`; rule: {}.){}",
        verdicts_text(&c),
        c.ours,
        c.profile,
        c.why,
        extended_text(&c)
    ))
}

/// "V" for a claim not about ESFQ; "V for the thesis' architecture, W with our
/// extensions" for one that is.
fn verdicts_text(c: &Claim) -> String {
    match &c.extended {
        None => c.verdict.text().to_string(),
        Some((e, _)) => format!(
            "{} for the thesis' architecture, {} with our extensions",
            c.verdict.text(),
            e.text()
        ),
    }
}

/// " With our extensions: …" for a claim about ESFQ.
fn extended_text(c: &Claim) -> String {
    c.extended
        .as_ref()
        .map_or(String::new(), |(_, ours)| format!(" With our extensions: {ours}."))
}

fn pct(x: f64) -> String {
    format!("{} %", super::template::decimal(x, 0))
}

/// Delays as text, runs of consecutive ones as ranges: `1–5, 10, 20`; `—` for none.
pub(super) fn delay_list(d: &[i64]) -> String {
    let mut parts: Vec<String> = Vec::new();
    let mut i = 0;
    while i < d.len() {
        let mut j = i;
        while j + 1 < d.len() && d[j + 1] == d[j] + 1 {
            j += 1;
        }
        parts.push(match j - i {
            0 => d[i].to_string(),
            1 => format!("{}, {}", d[i], d[j]),
            _ => format!("{}–{}", d[i], d[j]),
        });
        i = j + 1;
    }
    if parts.is_empty() {
        "—".into()
    } else {
        parts.join(", ")
    }
}

/// The span of the values, "—" when there are none (not "inf–-inf").
fn range(v: &[(i64, f64)]) -> String {
    if v.is_empty() {
        return "—".into();
    }
    let lo = v.iter().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let hi = v.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max);
    let (lo, hi) = (pct(lo), pct(hi));
    if lo == hi { lo } else { format!("{lo}–{hi}") }
}

/// Whether at delay `d` at least `pct` % of the test starts survive the delay (the
/// `reachable_pct` of an `upper_bound` table): only there can a learner reach `pct`.
fn ceiling_allows(bound: &Tab, d: i64, pct: f64) -> bool {
    bound
        .at_delay("reachable_pct", d)
        .is_ok_and(|c| c.is_some_and(|c| c >= pct))
}

/// The points at the thesis' delays 1–30: fig 5.7's full profile also runs d = 0,
/// which none of the delay claims is about.
fn delayed(v: Vec<(i64, f64)>) -> Vec<(i64, f64)> {
    v.into_iter().filter(|p| p.0 >= 1).collect()
}

/// Whether a learner whose 95 % interval starts at `low` has shown that it learned
/// something at a delay whose best floor (a policy that learns nothing) is `floor`:
/// only an interval wholly above the floor has.
pub(super) fn learns(low: f64, floor: f64) -> bool {
    low > floor
}

/// The verdict of a comparative claim ("A fails where B works") whose reference B
/// does or does not work here: without a working reference it says nothing.
pub(super) fn comparative(reference_works: bool, verdict: Verdict) -> Verdict {
    if reference_works { verdict } else { Verdict::NotTestable }
}

/// Whether at delay `d` a model-based controller (the beam oracle of an
/// `upper_bound` table) reaches `pct` % of the test starts: a threshold above what it
/// reaches asks more of a learner than is shown possible. Where there is no oracle
/// (the mountain car), the ceiling decides.
fn oracle_allows(bound: &Tab, d: i64, pct: f64) -> bool {
    match bound.at_delay("oracle_beam_pct", d) {
        Ok(Some(o)) => o >= pct,
        _ => ceiling_allows(bound, d, pct),
    }
}

/// The best floor at delay `d` of a `floors` table, on the held-out starts when
/// `held_out` (and the table has them), else on the test set.
fn floor_at(floors: &Tab, d: i64, held_out: bool) -> Result<Option<f64>> {
    let held = if held_out {
        floors.at_delay("best_floor_held_out_pct", d)?
    } else {
        None
    };
    Ok(match held {
        Some(f) => Some(f),
        None => floors.at_delay("best_floor_pct", d)?,
    })
}

/// Whether a `max_goal_reach` table holds held-out figures: the column exists and is
/// not all null (cells run without a held-out set leave it empty).
pub(super) fn has_held_out(max: &Tab) -> Result<bool> {
    any_value(max, "max_held_out_best")
}

/// Whether `column` exists in `t` and holds a value in some row: tables aggregated
/// before a column existed lack it, and cells without a held-out set leave it null.
pub(super) fn any_value(t: &Tab, column: &str) -> Result<bool> {
    if !t.has(column) {
        return Ok(false);
    }
    for row in 0..t.frame().height() {
        if t.f(column, row)?.is_some() {
            return Ok(true);
        }
    }
    Ok(false)
}

/// The verdict of a claim made of `of` parts of which `held` hold: all, some, none.
fn all_some_none(held: usize, of: usize) -> Verdict {
    if of > 0 && held == of {
        Verdict::Confirmed
    } else if held > 0 {
        Verdict::Partly
    } else {
        Verdict::NotReproduced
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The reading claims' ids name the claims their judges return, on the committed
    /// full results (which every profile's judges read alike).
    #[test]
    fn each_reading_claim_id_is_its_judges_claim() {
        let results = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../results");
        let r = Results::new(&results);
        let p = Profiles::parse(&["full"]).unwrap();
        for (id, judge) in READING_CLAIMS {
            assert_eq!(judge(&r, &p, Architecture::Thesis).unwrap().id, id);
            assert!(
                CLAIMS.iter().any(|j| std::ptr::fn_addr_eq(*j, judge)),
                "{id} is not in CLAIMS"
            );
        }
    }

    /// The two verdict columns read disjoint learner sets, fig 5.10's thesis column its
    /// set from before the widening, and only the ESFQ claims carry a second verdict.
    #[test]
    fn esfq_claims_have_two_verdict_columns_on_disjoint_learner_sets() {
        let (t, e) = (Architecture::Thesis.learners(), Architecture::Extensions.learners());
        assert!(t.iter().all(|l| !e.contains(l)), "{t:?} {e:?}");
        assert_eq!(Architecture::Thesis.fig5_10_learners(), ["esfq"]);
        let results = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../results");
        let all = claims(&Results::new(&results), &Profiles::parse(&["full"]).unwrap()).unwrap();
        for c in &all {
            let esfq = ["fig5.7-esfq", "fig5.8", "fig5.10-esfq", "fig5.7-narrow"].contains(&c.id);
            assert_eq!(c.extended.is_some(), esfq, "{}", c.id);
        }
        // A claim's verdict in the extensions' column can differ from the thesis'.
        let c = all.iter().find(|c| c.id == "fig5.7-esfq").unwrap();
        assert_eq!(extended_cell(c), c.extended.as_ref().unwrap().0.text());
    }

    #[test]
    fn a_range_spans_its_values_and_an_empty_one_is_a_dash() {
        assert_eq!(range(&[]), "—");
        assert_eq!(range(&[(1, 40.0)]), pct(40.0));
        assert_eq!(range(&[(1, 40.0), (2, 10.0)]), format!("{}–{}", pct(10.0), pct(40.0)));
    }

    #[test]
    fn a_learner_at_the_floor_never_learns() {
        // ESFQ's final tests sit at a constant push's 7 %: at the floor is not above it.
        assert!(!learns(7.0, 7.0));
        assert!(!learns(3.0, 7.0));
        assert!(learns(7.1, 7.0));
    }

    #[test]
    fn a_comparative_claim_with_a_failing_reference_is_not_testable() {
        for v in [Verdict::Confirmed, Verdict::Partly, Verdict::NotReproduced] {
            assert_eq!(comparative(false, v), Verdict::NotTestable);
            assert_eq!(comparative(true, v), v);
        }
    }
}
