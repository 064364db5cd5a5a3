//! The ultrasonic ring: sensors on the body edge, each a cone modelled by
//! several rays, with seeded noise, grouped as the paper's eq. (4).
//!
//! Default layout (Figure 3): eight sensors across the front, axes from -80 to
//! +80 degrees (160 degrees in all), numbered from the right (1) to the left
//! (8), 15 degree cones, 0-4 m. A cone is 7 rays 2.5 degrees apart, so at 4 m
//! neighbouring rays are 0.175 m apart: an obstacle at least 0.18 m wide
//! inside the cone is never missed at any range up to 4 m.

use super::geometry::{Vector, heading};
use super::robot::Pose;
use super::world::World;
use crate::rng::Noise;
use serde::Deserialize;
use std::sync::OnceLock;

#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SonarParams {
    /// Sensor axes relative to the heading, degrees, sensor 1 first.
    pub angles_deg: Vec<f64>,
    pub cone_deg: f64,
    pub range_m: f64,
    pub rays_per_cone: usize,
    /// Which sensors (1-based) make up each group; each group is the minimum of its sensors.
    pub right: Vec<usize>,
    pub front: Vec<usize>,
    pub left: Vec<usize>,
    /// The ray directions relative to the heading, computed once (see `Fan`).
    #[serde(skip)]
    fan: OnceLock<Fan>,
}

/// Unit vectors relative to the heading: each sensor's axis and its rays.
/// Rotating them by the heading costs one sine and cosine per reading
/// instead of one per ray. It remembers the layout it was built for, so a
/// changed layout is never read with stale directions.
#[derive(Debug, Clone, PartialEq)]
struct Fan {
    layout: (Vec<f64>, f64, usize),
    axes: Vec<Vector>,
    rays: Vec<Vec<Vector>>,
}

impl Fan {
    fn built_for(&self, params: &SonarParams) -> bool {
        let (angles, cone, rays) = &self.layout;
        *angles == params.angles_deg && *cone == params.cone_deg && *rays == params.rays_per_cone
    }

    fn of(params: &SonarParams) -> Fan {
        let half_cone = params.cone_deg.to_radians() / 2.0;
        let rays = params.rays_per_cone.max(1);
        let offset = |k: usize| {
            if rays == 1 {
                0.0
            } else {
                -half_cone + 2.0 * half_cone * k as f64 / (rays - 1) as f64
            }
        };
        Fan {
            layout: params.layout(),
            axes: params
                .angles_deg
                .iter()
                .map(|a| heading(a.to_radians()))
                .collect(),
            rays: params
                .angles_deg
                .iter()
                .map(|a| {
                    (0..rays)
                        .map(|k| heading(a.to_radians() + offset(k)))
                        .collect()
                })
                .collect(),
        }
    }
}

impl Default for SonarParams {
    fn default() -> Self {
        SonarParams {
            angles_deg: (0..8).map(|i| -80.0 + 160.0 * i as f64 / 7.0).collect(),
            cone_deg: 15.0,
            range_m: 4.0,
            rays_per_cone: 7,
            right: vec![1, 2, 3],
            front: vec![4, 5],
            left: vec![6, 7, 8],
            fan: OnceLock::new(),
        }
    }
}

/// Sensor noise; all zero by default.
#[derive(Debug, Clone, Copy, PartialEq, Deserialize, Default)]
#[serde(deny_unknown_fields, default)]
pub struct SonarNoise {
    /// Standard deviation of additive Gaussian noise, m.
    pub additive_m: f64,
    /// Standard deviation of noise proportional to the reading (0.01 = 1 %).
    pub proportional: f64,
    /// Probability that a reading is lost and returns the maximum range.
    pub dropout: f64,
}

/// The readings of one sensing step: each sensor and the three groups.
#[derive(Debug, Clone, PartialEq)]
pub struct Readings {
    pub sensors: Vec<f64>,
    pub right: f64,
    pub front: f64,
    pub left: f64,
}

impl SonarParams {
    /// What the ring reads at `pose` on a robot of radius `body_radius`.
    pub fn read(
        &self,
        world: &World,
        pose: &Pose,
        body_radius: f64,
        noise: &SonarNoise,
        rng: &mut Noise,
    ) -> Readings {
        let cached = self.fan.get_or_init(|| Fan::of(self));
        let rebuilt;
        let fan = if cached.built_for(self) {
            cached
        } else {
            rebuilt = Fan::of(self);
            &rebuilt
        };
        let (cos, sin) = (pose.theta.cos(), pose.theta.sin());
        let turn = |v: &Vector| Vector::new(cos * v.x - sin * v.y, sin * v.x + cos * v.y);
        let sensors: Vec<f64> = fan
            .axes
            .iter()
            .zip(&fan.rays)
            .map(|(axis, rays)| {
                let mount = pose.position + turn(axis) * body_radius;
                // A cone reads its nearest ray, so each ray need only look as
                // far as the nearest one so far: the same minimum, found sooner.
                let clean = rays.iter().fold(self.range_m, |nearest, ray| {
                    world.ray(&mount, &turn(ray), nearest)
                });
                self.noisy(clean, noise, rng)
            })
            .collect();
        self.readings_of(sensors)
    }

    /// The readings of single sensors (`sensors[k]` is sensor k + 1), with
    /// the groups (eq. 4) made from them: also what a real robot's report is
    /// turned into.
    pub fn readings_of(&self, sensors: Vec<f64>) -> Readings {
        let group = |members: &[usize]| {
            members
                .iter()
                .filter_map(|m| m.checked_sub(1).and_then(|i| sensors.get(i)))
                .copied()
                .fold(self.range_m, f64::min)
        };
        Readings {
            right: group(&self.right),
            front: group(&self.front),
            left: group(&self.left),
            sensors,
        }
    }

    fn layout(&self) -> (Vec<f64>, f64, usize) {
        (self.angles_deg.clone(), self.cone_deg, self.rays_per_cone)
    }

    fn noisy(&self, clean: f64, noise: &SonarNoise, rng: &mut Noise) -> f64 {
        if noise.dropout > 0.0 && rng.uniform() < noise.dropout {
            return self.range_m;
        }
        let mut value = clean;
        if noise.additive_m > 0.0 {
            value += noise.additive_m * rng.normal();
        }
        if noise.proportional > 0.0 {
            value += noise.proportional * clean * rng.normal();
        }
        value.clamp(0.0, self.range_m)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::geometry::{Circle, Point, Segment};

    fn pose() -> Pose {
        Pose {
            position: Point::origin(),
            theta: 0.0,
        }
    }

    #[test]
    fn a_wall_ahead_is_read_by_the_front_sensors_at_its_range() {
        let world = World::new(
            vec![Segment::new(Point::new(2.2, -5.0), Point::new(2.2, 5.0))],
            vec![],
            vec![],
        );
        let sonar = SonarParams::default();
        let r = sonar.read(
            &world,
            &pose(),
            0.2,
            &SonarNoise::default(),
            &mut Noise::new(1),
        );
        // Sensors 4 and 5 point at +-11.4 deg; their cones' nearest ray is the one
        // closest to the wall's normal: 11.43 - 7.5 = 3.93 deg off.
        let axis = (80.0f64 - 160.0 * 3.0 / 7.0).to_radians();
        let mount = 0.2 * axis.cos();
        let nearest = (2.2 - mount) / (axis - 7.5f64.to_radians()).cos();
        assert!((r.front - nearest).abs() < 1e-9, "{} vs {nearest}", r.front);
        assert!(r.right > r.front && r.left > r.front);
        // eq. (4): each group is the minimum of its sensors.
        assert_eq!(r.right, r.sensors[0..3].iter().copied().fold(4.0, f64::min));
        assert_eq!(r.front, r.sensors[3].min(r.sensors[4]));
    }

    #[test]
    fn a_post_at_the_cone_edge_is_seen_and_nothing_reads_max_range() {
        let sonar = SonarParams::default();
        let axis = sonar.angles_deg[7].to_radians(); // the leftmost sensor
        let mount = Point::new(0.2 * axis.cos(), 0.2 * axis.sin());
        let edge = axis + 7.5f64.to_radians();
        let post = Circle {
            center: mount + heading(edge) * 3.0,
            radius: 0.05,
        };
        let world = World::new(vec![], vec![post], vec![]);
        let r = sonar.read(
            &world,
            &pose(),
            0.2,
            &SonarNoise::default(),
            &mut Noise::new(1),
        );
        assert!((r.sensors[7] - 2.95).abs() < 1e-9, "{}", r.sensors[7]);
        let empty = sonar.read(
            &World::default(),
            &pose(),
            0.2,
            &SonarNoise::default(),
            &mut Noise::new(1),
        );
        assert!(empty.sensors.iter().all(|&d| d == 4.0));
        // Dropouts return the maximum range.
        let lost = sonar.read(
            &world,
            &pose(),
            0.2,
            &SonarNoise {
                dropout: 1.0,
                ..SonarNoise::default()
            },
            &mut Noise::new(1),
        );
        assert_eq!(lost.left, 4.0);
    }
}
