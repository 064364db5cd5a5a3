//! Taking a behaviour out of a controller without editing its file, e.g. to
//! run the paper's BBFM without local-minimum avoidance (its Figure 12).

use super::{Controller, Fusion};

impl Controller {
    /// Removes the behaviour `name` from every fusion (the active one and the
    /// alternatives), so it no longer takes part in any decision, whichever
    /// fusion is selected. Its rules stay in the IR (and are still checked).
    pub fn disable_behaviour(&mut self, name: &str) -> Result<(), NoSuchBehaviour> {
        let Some(index) = self.behaviours.iter().position(|b| b.name == name) else {
            return Err(NoSuchBehaviour {
                name: name.to_string(),
                known: self.behaviours.iter().map(|b| b.name.clone()).collect(),
            });
        };
        let fusions = std::iter::once(&mut self.fusion)
            .chain(self.alternatives.iter_mut().map(|a| &mut a.fusion));
        for fusion in fusions {
            match fusion {
                Fusion::Lexicographic { priority, .. } => priority.retain(|&b| b != index),
                Fusion::Blend { behaviours, .. } | Fusion::Aggregate { behaviours, .. } => {
                    behaviours.retain(|&b| b != index)
                }
            }
        }
        Ok(())
    }
}

/// `disable_behaviour` of a name the file has no behaviour of.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NoSuchBehaviour {
    pub name: String,
    /// The file's behaviours.
    pub known: Vec<String>,
}

impl std::fmt::Display for NoSuchBehaviour {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let (name, known) = (&self.name, self.known.join(", "));
        write!(
            f,
            "no behaviour `{name}` to disable; the behaviours are {known}"
        )
    }
}

impl std::error::Error for NoSuchBehaviour {}
