//! The first page's bounds (issue 40): a reader gets the answer in two minutes, so the
//! abstract stays within [`ABSTRACT_WORDS`] words, "In short" within
//! [`IN_SHORT_WORDS`], and the first image is the headline figure. Checked on the
//! generated text, where every placeholder has become its number, each time the paper
//! is written.

use anyhow::{Result, bail};

pub const ABSTRACT_WORDS: usize = 150;
pub const IN_SHORT_WORDS: usize = 300;
/// The first image of the write-up.
pub const HEADLINE_FIGURE: &str = "figures/headline-full.png";

/// Words as a reader counts them: runs between whitespace that hold a letter or a
/// digit ("%" and "=" are not words; "d", "13" and "fig" are).
pub fn words(text: &str) -> usize {
    text.split_whitespace()
        .filter(|w| w.chars().any(char::is_alphanumeric))
        .count()
}

/// The abstract: from its bold label to the next blank line.
fn abstract_of(text: &str) -> Option<&str> {
    let start = text.find("**Abstract.**")?;
    let rest = &text[start + "**Abstract.**".len()..];
    Some(rest.split("\n\n").next().unwrap_or(rest))
}

/// "In short": from its heading to the next heading of its level or above.
fn in_short_of(text: &str) -> Option<&str> {
    let start = text.find("\n## In short\n")? + "\n## In short\n".len();
    let rest = &text[start..];
    Some(rest.find("\n## ").map_or(rest, |end| &rest[..end]))
}

/// Fails with what to shorten when the generated write-up breaks a bound.
pub fn check(text: &str) -> Result<()> {
    let Some(a) = abstract_of(text) else {
        bail!("the write-up has no **Abstract.** paragraph");
    };
    if words(a) > ABSTRACT_WORDS {
        bail!(
            "the abstract has {} words (at most {ABSTRACT_WORDS}): shorten it",
            words(a)
        );
    }
    let Some(s) = in_short_of(text) else {
        bail!("the write-up has no \"## In short\" section");
    };
    if words(s) > IN_SHORT_WORDS {
        bail!(
            "\"In short\" has {} words (at most {IN_SHORT_WORDS}): move details to their sections",
            words(s)
        );
    }
    match text.find("![") {
        Some(i) if text[i..].lines().next().is_some_and(|l| l.contains(HEADLINE_FIGURE)) => Ok(()),
        Some(i) => bail!(
            "the first image is `{}`, not the headline figure {HEADLINE_FIGURE}",
            text[i..].lines().next().unwrap_or_default()
        ),
        None => bail!("the write-up shows no image; its first must be {HEADLINE_FIGURE}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn page(abstract_words: usize, short_words: usize, image: &str) -> String {
        format!(
            "# T\n\n**Abstract.** {}\n\n![x]({image})\n\n## In short\n\n{}\n\n## The claims\n\nmore words here\n",
            vec!["word"; abstract_words].join(" "),
            vec!["w %"; short_words].join(" ")
        )
    }

    #[test]
    fn words_count_tokens_with_a_letter_or_digit() {
        assert_eq!(words("at d = 1: 96 % of **held-out** starts"), 7);
    }

    #[test]
    fn the_bounds_hold_at_their_limits_and_fail_one_word_beyond() {
        let fig = "../figures/headline-full.png";
        assert!(check(&page(ABSTRACT_WORDS, IN_SHORT_WORDS, fig)).is_ok());
        let e = check(&page(ABSTRACT_WORDS + 1, 10, fig)).unwrap_err().to_string();
        assert!(e.contains("151 words"), "{e}");
        let e = check(&page(10, IN_SHORT_WORDS + 1, fig)).unwrap_err().to_string();
        assert!(e.contains("301 words"), "{e}");
        let e = check(&page(10, 10, "../figures/fig5.7-full.png"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("not the headline figure"), "{e}");
    }

    #[test]
    fn the_committed_write_up_keeps_its_first_page_within_bounds() {
        let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../paper/replication.md");
        check(&std::fs::read_to_string(p).unwrap()).unwrap();
        let fig = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("..")
            .join(HEADLINE_FIGURE);
        for ext in ["png", "svg", "json"] {
            assert!(fig.with_extension(ext).exists(), "{ext}");
        }
    }
}
