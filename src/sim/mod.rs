//! Stage 6: the bundled simulator. A differential-drive robot with the
//! paper's sonar ring in a 2-D world, driven by any compiled controller, with
//! the paper's metrics (section 3).
//!
//! It knows the engine (to decide) and nothing of text or files: scenarios
//! arrive as text plus a loader for the maps they name.

pub mod controller;
pub mod geometry;
pub mod grid;
pub mod index;
pub mod map;
pub mod plot;

pub mod robot;
pub mod run;
pub mod scenario;
pub mod sonar;
pub mod summary;
pub mod sweep;
pub mod world;
