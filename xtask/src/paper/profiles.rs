//! Which profile's tables each target of the write-up is read from, as a placeholder
//! names it (`default fig5.7=full`). Pure parsing: it reads no table.

use anyhow::{Result, anyhow, bail};

/// Which profile's tables each target is read from: a default and per-target
/// exceptions, written `default fig5.7=full fig5.8=full` in a placeholder.
#[derive(Debug, Clone)]
pub struct Profiles {
    default: String,
    by_target: Vec<(String, String)>,
}

impl Profiles {
    /// Every target from one profile.
    #[cfg(test)]
    pub fn all(profile: &str) -> Profiles {
        Profiles {
            default: profile.to_string(),
            by_target: Vec::new(),
        }
    }

    /// Parse `DEFAULT [TARGET=PROFILE …]`.
    pub fn parse(words: &[&str]) -> Result<Profiles> {
        let [default, rest @ ..] = words else {
            bail!("wants a profile, then TARGET=PROFILE exceptions, e.g. `default fig5.7=full`");
        };
        if default.contains('=') {
            bail!("the first word must be the default profile, not `{default}`");
        }
        let mut by_target = Vec::new();
        for w in rest {
            let (t, p) = w
                .split_once('=')
                .ok_or_else(|| anyhow!("`{w}` is not TARGET=PROFILE"))?;
            by_target.push((t.to_string(), p.to_string()));
        }
        Ok(Profiles {
            default: default.to_string(),
            by_target,
        })
    }

    /// The profile `target` is read from.
    pub fn of(&self, target: &str) -> &str {
        self.by_target
            .iter()
            .find(|(t, _)| t == target)
            .map_or(self.default.as_str(), |(_, p)| p.as_str())
    }
}
