//! Taking a behaviour out of a controller without editing its file, e.g. to
//! run the paper's BBFM without local-minimum avoidance (its Figure 12).

use super::{Controller, Fusion};

impl Controller {
    /// Removes the behaviour `name` from every fusion (the active one and the
    /// alternatives), so it no longer takes part in any decision, whichever
    /// fusion is selected. Its rules stay in the IR (and are still checked).
    pub fn disable_behaviour(&mut self, name: &str) -> Result<(), String> {
        let Some(index) = self.behaviours.iter().position(|b| b.name == name) else {
            let known: Vec<&str> = self.behaviours.iter().map(|b| b.name.as_str()).collect();
            return Err(format!(
                "no behaviour `{name}` to disable; the behaviours are {}",
                known.join(", ")
            ));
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
