//! Scenario files (`scenarios/*.toml`): the world, the start and the goal,
//! and the run settings, with the paper's values as defaults.
//!
//! Reading a scenario never touches the file system itself: the caller (the
//! CLI) passes a loader for the map files a scenario names, so that every
//! error comes back as diagnostics on the file it is in.

use super::geometry::{Circle, Point, Segment};
use super::map;
use super::robot::{Pose, RobotParams};
use super::sonar::{SonarNoise, SonarParams};
use super::world::World;
use crate::diagnostic::{Diagnostic, Problem};
use crate::source::{SourceFile, Span};
use serde::Deserialize;
use std::path::Path;
use toml::Spanned;

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct File {
    name: Option<String>,
    start: Spanned<Start>,
    goal: Spanned<Goal>,
    #[serde(default = "defaults::time_limit")]
    time_limit_s: f64,
    #[serde(default = "defaults::tolerance")]
    tolerance_m: f64,
    #[serde(default = "defaults::runs")]
    runs: usize,
    #[serde(default)]
    seed: u64,
    #[serde(default = "defaults::period")]
    control_period_s: f64,
    #[serde(default = "defaults::stuck")]
    stuck_time_s: f64,
    map: Option<Spanned<String>>,
    #[serde(default)]
    rectangle: Vec<Rectangle>,
    #[serde(default)]
    circle: Vec<CircleKey>,
    #[serde(default)]
    polygon: Vec<Polygon>,
    #[serde(default)]
    wall: Vec<Wall>,
    #[serde(default)]
    noise: NoiseKeys,
    #[serde(default)]
    robot: RobotParams,
    #[serde(default)]
    sonar: SonarParams,
    #[serde(default)]
    paper: std::collections::BTreeMap<String, PaperResult>,
}

/// What the paper reports for one controller in this world (`[paper.NAME]`),
/// shown beside our results by `bbfm compare`. Every field is optional.
#[derive(Debug, Clone, PartialEq, Deserialize, serde::Serialize, Default)]
#[serde(deny_unknown_fields)]
pub struct PaperResult {
    /// Where in the paper, e.g. "Table 4".
    pub source: Option<String>,
    /// "reached" or "failed", when the paper says which.
    pub outcome: Option<PaperOutcome>,
    pub distance_m: Option<f64>,
    pub time_s: Option<f64>,
    pub smoothness_deg: Option<f64>,
    pub target_error_m: Option<f64>,
    pub u_avg: Option<f64>,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PaperOutcome {
    Reached,
    Failed,
}

mod defaults {
    pub fn time_limit() -> f64 {
        120.0
    }
    pub fn tolerance() -> f64 {
        0.05
    }
    pub fn runs() -> usize {
        15
    }
    pub fn period() -> f64 {
        0.1
    }
    pub fn stuck() -> f64 {
        20.0
    }
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Start {
    x: f64,
    y: f64,
    theta_deg: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Goal {
    x: f64,
    y: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Rectangle {
    min: [f64; 2],
    max: [f64; 2],
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CircleKey {
    center: [f64; 2],
    radius: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Polygon {
    points: Vec<[f64; 2]>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct Wall {
    from: [f64; 2],
    to: [f64; 2],
}

#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
struct NoiseKeys {
    #[serde(flatten)]
    sonar: SonarNoise,
    /// Proportional standard deviation of the encoders' u and omega.
    odometry: f64,
}

/// A loaded scenario, ready to run.
#[derive(Debug, Clone)]
pub struct Scenario {
    pub name: String,
    pub world: World,
    pub start: Pose,
    pub goal: Point,
    pub time_limit_s: f64,
    pub tolerance_m: f64,
    pub runs: usize,
    pub seed: u64,
    pub control_period_s: f64,
    pub stuck_time_s: f64,
    pub robot: RobotParams,
    pub sonar: SonarParams,
    pub sonar_noise: SonarNoise,
    pub odometry_noise: f64,
    /// The paper's own results here, by controller name.
    pub paper: std::collections::BTreeMap<String, PaperResult>,
}

/// What went wrong, on which file (the scenario or a map it names).
#[derive(Debug)]
pub struct Failure {
    pub file: SourceFile,
    pub diagnostics: Vec<Diagnostic>,
}

/// Reads a file named by the scenario, relative to the scenario's folder.
pub type Loader<'a> = &'a dyn Fn(&Path) -> Result<Vec<u8>, String>;

fn span(range: std::ops::Range<usize>) -> Span {
    Span::new(range.start, range.end)
}

fn invalid(
    at: Span,
    message: impl Into<String>,
    label: impl Into<String>,
    help: impl Into<String>,
) -> Diagnostic {
    Problem::ScenarioInvalid {
        message: message.into(),
        label: label.into(),
        help: help.into(),
    }
    .at(at)
}

/// Parses and checks a scenario; `folder` is where its relative paths start.
pub fn load(file: &SourceFile, folder: &Path, read: Loader) -> Result<Scenario, Failure> {
    let fail = |diagnostics| Failure {
        file: file.clone(),
        diagnostics,
    };
    let parsed: File = toml::from_str(&file.text).map_err(|error| {
        let at = error.span().map(span).unwrap_or_default();
        fail(vec![
            Problem::ScenarioSyntax {
                message: error.message().to_string(),
            }
            .at(at),
        ])
    })?;
    let mut errors = Vec::new();
    let (mut segments, mut circles, mut grids) = (Vec::new(), Vec::new(), Vec::new());
    let p = |xy: [f64; 2]| Point::new(xy[0], xy[1]);
    for r in &parsed.rectangle {
        let (a, b) = (p(r.min), p(r.max));
        let corners = [a, Point::new(b.x, a.y), b, Point::new(a.x, b.y)];
        segments.extend((0..4).map(|i| Segment::new(corners[i], corners[(i + 1) % 4])));
    }
    for polygon in &parsed.polygon {
        let n = polygon.points.len();
        segments.extend(
            (0..n).map(|i| Segment::new(p(polygon.points[i]), p(polygon.points[(i + 1) % n]))),
        );
    }
    segments.extend(parsed.wall.iter().map(|w| Segment::new(p(w.from), p(w.to))));
    circles.extend(parsed.circle.iter().map(|c| Circle {
        center: p(c.center),
        radius: c.radius,
    }));
    if let Some(map_name) = &parsed.map {
        let yaml_path = folder.join(map_name.get_ref());
        match load_map(&yaml_path, read) {
            Ok(grid) => grids.push(grid),
            Err(MapFailure::Missing(message)) => errors.push(invalid(
                span(map_name.span()),
                format!("cannot read the map `{}`: {message}", yaml_path.display()),
                "map file",
                "the path is relative to the scenario file",
            )),
            Err(MapFailure::Invalid(failure)) => return Err(failure),
        }
    }
    let start = parsed.start.get_ref();
    let goal = parsed.goal.get_ref();
    let numbers = [
        start.x,
        start.y,
        start.theta_deg,
        goal.x,
        goal.y,
        parsed.time_limit_s,
        parsed.tolerance_m,
        parsed.control_period_s,
    ];
    if numbers.iter().any(|v| !v.is_finite()) {
        errors.push(invalid(
            span(parsed.start.span()),
            "the scenario has a number that is not finite",
            "here or in the goal or settings",
            "write finite numbers",
        ));
    }
    let far = |x: f64, y: f64| {
        x.abs() > super::map::MAX_COORDINATE_M || y.abs() > super::map::MAX_COORDINATE_M
    };
    for (place, x, y, at) in [
        ("start", start.x, start.y, parsed.start.span()),
        ("goal", goal.x, goal.y, parsed.goal.span()),
    ] {
        if x.is_finite() && y.is_finite() && far(x, y) {
            errors.push(invalid(
                span(at),
                format!("the {place} must lie within a million metres of 0"),
                place,
                "give coordinates in metres, e.g. `x = 1.5`",
            ));
        }
    }
    // Obstacles with a coordinate that is not a finite number (or a circle
    // without a positive radius) cannot be placed: say so and leave them out.
    let finite = |q: &Point| q.x.is_finite() && q.y.is_finite();
    let bad_segments = segments
        .iter()
        .filter(|s| !(finite(&s.a) && finite(&s.b)))
        .count();
    let bad_circles = circles
        .iter()
        .filter(|c| !(finite(&c.center) && c.radius.is_finite() && c.radius > 0.0))
        .count();
    if bad_segments + bad_circles > 0 {
        errors.push(invalid(
            span(parsed.start.span()),
            format!(
                "{bad_segments} wall or polygon edge(s) and {bad_circles} circle(s) have a coordinate that is not a finite number or a radius that is not positive"
            ),
            "in this scenario",
            "give every obstacle finite coordinates and every circle a positive radius",
        ));
        segments.retain(|s| finite(&s.a) && finite(&s.b));
        circles.retain(|c| finite(&c.center) && c.radius.is_finite() && c.radius > 0.0);
    }
    let world = World::new(segments, circles, grids);
    let position = Point::new(start.x, start.y);
    let clearance = world.clearance(&position, 10.0);
    if clearance < parsed.robot.body_radius_m {
        errors.push(invalid(
            span(parsed.start.span()),
            format!(
                "the robot starts inside an obstacle: its body (radius {} m) is {:.3} m from the nearest one",
                parsed.robot.body_radius_m, clearance
            ),
            "start",
            "move the start, or the obstacle",
        ));
    }
    if !(parsed.control_period_s.is_finite()
        && parsed.control_period_s > 0.0
        && parsed.time_limit_s.is_finite()
        && parsed.time_limit_s > 0.0
        && parsed.tolerance_m.is_finite()
        && parsed.tolerance_m > 0.0
        && parsed.runs > 0)
    {
        errors.push(invalid(
            Span::new(0, 0),
            "control_period_s, time_limit_s, tolerance_m and runs must be positive and finite",
            "settings",
            "check the settings",
        ));
    }
    // Bounds that keep one command finite: a run, a sonar reading, a batch.
    if parsed.control_period_s > 0.0 && parsed.time_limit_s / parsed.control_period_s > 10_000_000.0
    {
        errors.push(invalid(
            Span::new(0, 0),
            "a run would take more than 10,000,000 control steps",
            "time_limit_s / control_period_s",
            "shorten time_limit_s or lengthen control_period_s",
        ));
    }
    // The body is moved in sub-steps of a quarter of its radius (`run`), and a
    // run lasts at least one period: bound the sub-steps a run may take.
    let horizon_s = parsed.time_limit_s.max(parsed.control_period_s);
    let reach_radii = parsed.robot.u_max * horizon_s / parsed.robot.body_radius_m;
    if reach_radii > 25_000_000.0 {
        errors.push(invalid(
            Span::new(0, 0),
            format!(
                "a run could drive the robot {:.3e} m (u_max x max(time_limit_s, control_period_s)), more than 25,000,000 body radii: it would take too long to simulate",
                parsed.robot.u_max * horizon_s
            ),
            "time_limit_s, control_period_s and [robot] u_max",
            "shorten time_limit_s or control_period_s, or lower [robot] u_max",
        ));
    }
    if parsed.runs > 100_000
        || parsed.sonar.rays_per_cone > 1_000
        || parsed.sonar.angles_deg.len() > 64
    {
        errors.push(invalid(
            Span::new(0, 0),
            "runs <= 100,000, rays_per_cone <= 1,000 and at most 64 sonars",
            "settings",
            "lower runs, [sonar] rays_per_cone or the number of angles",
        ));
    }
    let sonar = &parsed.sonar;
    let positive = |v: f64| v.is_finite() && v > 0.0;
    let group_ok =
        |g: &[usize]| !g.is_empty() && g.iter().all(|&i| (1..=sonar.angles_deg.len()).contains(&i));
    if sonar.angles_deg.is_empty()
        || sonar.angles_deg.iter().any(|a| !a.is_finite())
        || !positive(sonar.range_m)
        || !(sonar.cone_deg.is_finite() && sonar.cone_deg >= 0.0)
        || sonar.rays_per_cone == 0
        || !(group_ok(&sonar.right) && group_ok(&sonar.front) && group_ok(&sonar.left))
    {
        errors.push(invalid(
            Span::new(0, 0),
            "the sonar ring needs at least one sensor at a finite angle, a positive range, a cone of 0 degrees or more, at least one ray per cone, and groups that name existing sensors (1-based)",
            "sonar",
            "check [sonar]",
        ));
    }
    let robot = &parsed.robot;
    if ![
        robot.wheel_radius_m,
        robot.wheel_base_m,
        robot.body_radius_m,
        robot.u_max,
        robot.omega_max,
        robot.wheel_speed_max,
    ]
    .into_iter()
    .all(positive)
        || ![robot.u_accel_max, robot.omega_accel_max]
            .into_iter()
            .all(|v| v.is_finite() && v >= 0.0)
    {
        errors.push(invalid(
            Span::new(0, 0),
            "every [robot] size, speed and rate limit must be a positive finite number (acceleration limits 0 for none)",
            "robot",
            "check [robot]",
        ));
    }
    if !positive(parsed.stuck_time_s) {
        errors.push(invalid(
            Span::new(0, 0),
            "stuck_time_s must be a positive finite number of seconds",
            "settings",
            "e.g. `stuck_time_s = 20`",
        ));
    }
    if !errors.is_empty() {
        return Err(fail(errors));
    }
    Ok(Scenario {
        name: parsed.name.unwrap_or_else(|| file.name.clone()),
        world,
        start: Pose {
            position,
            theta: start.theta_deg.to_radians(),
        },
        goal: Point::new(goal.x, goal.y),
        time_limit_s: parsed.time_limit_s,
        tolerance_m: parsed.tolerance_m,
        runs: parsed.runs,
        seed: parsed.seed,
        control_period_s: parsed.control_period_s,
        stuck_time_s: parsed.stuck_time_s,
        robot: parsed.robot,
        sonar: parsed.sonar,
        sonar_noise: parsed.noise.sonar,
        odometry_noise: parsed.noise.odometry,
        paper: parsed.paper,
    })
}

enum MapFailure {
    Missing(String),
    Invalid(Failure),
}

fn load_map(yaml_path: &Path, read: Loader) -> Result<super::world::Grid, MapFailure> {
    let bytes = read(yaml_path).map_err(MapFailure::Missing)?;
    let yaml = SourceFile::new(
        yaml_path.display().to_string(),
        String::from_utf8_lossy(&bytes).into_owned(),
    );
    let spec = map::parse_yaml(&yaml).map_err(|diagnostics| {
        MapFailure::Invalid(Failure {
            file: yaml.clone(),
            diagnostics,
        })
    })?;
    let image_path = yaml_path
        .parent()
        .unwrap_or(Path::new("."))
        .join(&spec.image.0);
    let image_fail = |message: String| {
        MapFailure::Invalid(Failure {
            file: yaml.clone(),
            diagnostics: vec![
                Problem::MapInvalid {
                    message,
                    help: "the image is a PGM (P5 or P2) next to the YAML".into(),
                }
                .at(spec.image.1),
            ],
        })
    };
    let image = read(&image_path).map_err(|e| {
        image_fail(format!(
            "cannot read the image `{}`: {e}",
            image_path.display()
        ))
    })?;
    let (width, height, pixels) = map::parse_pgm(&image)
        .map_err(|e| image_fail(format!("`{}`: {e}", image_path.display())))?;
    Ok(map::grid(&spec, width, height, &pixels))
}
