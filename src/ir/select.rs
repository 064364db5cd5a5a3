//! Choosing one of a file's named fusions instead of its default, e.g. to run
//! the paper's behaviours under context-dependent blending (`fusion cdb: blend`).

use super::Controller;

impl Controller {
    /// Makes the alternative fusion `name` the active one (`Controller::fusion`).
    pub fn select_fusion(&mut self, name: &str) -> Result<(), NoSuchFusion> {
        let Some(alternative) = self.alternatives.iter().find(|a| a.name == name) else {
            return Err(NoSuchFusion {
                name: name.to_string(),
                known: self.alternatives.iter().map(|a| a.name.clone()).collect(),
            });
        };
        self.fusion = alternative.fusion.clone();
        self.selected = Some(name.to_string());
        Ok(())
    }
}

/// `select_fusion` of a name the file has no fusion of.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct NoSuchFusion {
    pub name: String,
    /// The file's named fusions.
    pub known: Vec<String>,
}

impl std::fmt::Display for NoSuchFusion {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let name = &self.name;
        if self.known.is_empty() {
            write!(
                f,
                "no fusion `{name}` to select; the file has only its default fusion"
            )
        } else {
            let known = self.known.join(", ");
            write!(
                f,
                "no fusion `{name}` to select; the named fusions are {known}"
            )
        }
    }
}

impl std::error::Error for NoSuchFusion {}
