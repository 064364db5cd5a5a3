//! Choosing one of a file's named fusions instead of its default, e.g. to run
//! the paper's behaviours under context-dependent blending (`fusion cdb: blend`).

use super::Controller;

impl Controller {
    /// Makes the alternative fusion `name` the active one (`Controller::fusion`).
    pub fn select_fusion(&mut self, name: &str) -> Result<(), String> {
        let Some(alternative) = self.alternatives.iter().find(|a| a.name == name) else {
            let known: Vec<&str> = self.alternatives.iter().map(|a| a.name.as_str()).collect();
            return Err(if known.is_empty() {
                format!("no fusion `{name}` to select; the file has only its default fusion")
            } else {
                format!(
                    "no fusion `{name}` to select; the named fusions are {}",
                    known.join(", ")
                )
            });
        };
        self.fusion = alternative.fusion.clone();
        self.selected = Some(name.to_string());
        Ok(())
    }
}
