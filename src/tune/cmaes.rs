//! CMA-ES (Hansen, "The CMA Evolution Strategy: A Tutorial", 2016), in its
//! ask/tell form so that the caller evaluates a whole generation at once, in
//! parallel, and the search stays deterministic for a seed.
//!
//! Each generation samples `lambda` points x_k = m + sigma B D z_k with z_k
//! standard normal, ranks them by their scores (lower is better) and moves
//! the mean to the weighted mean of the best `mu`; the evolution paths p_sigma
//! and p_c adapt the step size (cumulative step-size adaptation) and the
//! covariance C = B D^2 B^T (rank-one and rank-mu updates). Every constant is
//! the tutorial's default (its Table 1).

use crate::rng::Noise;
use nalgebra::{DMatrix, DVector, SymmetricEigen};

/// The state of one search.
#[derive(Debug, Clone)]
pub struct Cmaes {
    dimension: usize,
    lambda: usize,
    mu: usize,
    weights: Vec<f64>,
    mu_eff: f64,
    c_sigma: f64,
    d_sigma: f64,
    c_c: f64,
    c_1: f64,
    c_mu: f64,
    chi_n: f64,
    mean: DVector<f64>,
    sigma: f64,
    covariance: DMatrix<f64>,
    /// C = B diag(d)^2 B^T.
    b: DMatrix<f64>,
    d: DVector<f64>,
    p_sigma: DVector<f64>,
    p_c: DVector<f64>,
    generation: usize,
    rng: Noise,
    /// The standard normal draws of the last `ask`, for `tell`.
    last_z: Vec<DVector<f64>>,
}

impl Cmaes {
    /// A search from `start` with step size `sigma` and `lambda` samples per
    /// generation (at least 2; the tutorial's default is 4 + 3 ln n).
    pub fn new(start: &[f64], sigma: f64, lambda: usize, seed: u64) -> Cmaes {
        let n = start.len();
        let lambda = lambda.max(2);
        let mu = lambda / 2;
        let raw: Vec<f64> = (0..mu)
            .map(|i| ((lambda as f64 + 1.0) / 2.0).ln() - ((i + 1) as f64).ln())
            .collect();
        let total: f64 = raw.iter().sum();
        let weights: Vec<f64> = raw.iter().map(|w| w / total).collect();
        let mu_eff = 1.0 / weights.iter().map(|w| w * w).sum::<f64>();
        let nf = n as f64;
        let c_sigma = (mu_eff + 2.0) / (nf + mu_eff + 5.0);
        let d_sigma = 1.0 + 2.0 * (((mu_eff - 1.0) / (nf + 1.0)).sqrt() - 1.0).max(0.0) + c_sigma;
        let c_c = (4.0 + mu_eff / nf) / (nf + 4.0 + 2.0 * mu_eff / nf);
        let c_1 = 2.0 / ((nf + 1.3).powi(2) + mu_eff);
        let c_mu =
            (1.0 - c_1).min(2.0 * (mu_eff - 2.0 + 1.0 / mu_eff) / ((nf + 2.0).powi(2) + mu_eff));
        let chi_n = nf.sqrt() * (1.0 - 1.0 / (4.0 * nf) + 1.0 / (21.0 * nf * nf));
        Cmaes {
            dimension: n,
            lambda,
            mu,
            weights,
            mu_eff,
            c_sigma,
            d_sigma,
            c_c,
            c_1,
            c_mu,
            chi_n,
            mean: DVector::from_column_slice(start),
            sigma,
            covariance: DMatrix::identity(n, n),
            b: DMatrix::identity(n, n),
            d: DVector::from_element(n, 1.0),
            p_sigma: DVector::zeros(n),
            p_c: DVector::zeros(n),
            generation: 0,
            rng: Noise::new(seed),
            last_z: Vec::new(),
        }
    }

    /// The samples of the next generation.
    pub fn ask(&mut self) -> Vec<Vec<f64>> {
        self.last_z = (0..self.lambda)
            .map(|_| DVector::from_fn(self.dimension, |_, _| self.rng.normal()))
            .collect();
        self.last_z
            .iter()
            .map(|z| {
                let y = &self.b * self.d.component_mul(z);
                (&self.mean + self.sigma * y).iter().copied().collect()
            })
            .collect()
    }

    /// Draws sample `k` of the last `ask` afresh (resampling: a sample that
    /// breaks a constraint is replaced before it is scored), returning it.
    pub fn redraw(&mut self, k: usize) -> Vec<f64> {
        self.last_z[k] = DVector::from_fn(self.dimension, |_, _| self.rng.normal());
        let y = &self.b * self.d.component_mul(&self.last_z[k]);
        (&self.mean + self.sigma * y).iter().copied().collect()
    }

    /// Updates the distribution from the scores of the last `ask`'s samples,
    /// in the same order (lower is better; ties keep the sample order).
    pub fn tell(&mut self, scores: &[f64]) {
        assert_eq!(scores.len(), self.last_z.len(), "one score per sample");
        let n = self.dimension as f64;
        let mut order: Vec<usize> = (0..scores.len()).collect();
        order.sort_by(|&a, &b| scores[a].total_cmp(&scores[b]));
        let bd = &self.b * DMatrix::from_diagonal(&self.d);
        let ys: Vec<DVector<f64>> = order[..self.mu]
            .iter()
            .map(|&k| &bd * &self.last_z[k])
            .collect();
        let z_mean = order[..self.mu]
            .iter()
            .zip(&self.weights)
            .fold(DVector::zeros(self.dimension), |acc, (&k, w)| {
                acc + *w * &self.last_z[k]
            });
        let y_mean = ys
            .iter()
            .zip(&self.weights)
            .fold(DVector::zeros(self.dimension), |acc, (y, w)| acc + *w * y);
        self.mean += self.sigma * &y_mean;
        // C^(-1/2) y_mean = B z_mean.
        self.p_sigma = (1.0 - self.c_sigma) * &self.p_sigma
            + (self.c_sigma * (2.0 - self.c_sigma) * self.mu_eff).sqrt() * (&self.b * &z_mean);
        self.generation += 1;
        let decay = (1.0 - (1.0 - self.c_sigma).powi(2 * self.generation as i32)).sqrt();
        let h_sigma = self.p_sigma.norm() / decay / self.chi_n < 1.4 + 2.0 / (n + 1.0);
        let h = if h_sigma { 1.0 } else { 0.0 };
        self.p_c = (1.0 - self.c_c) * &self.p_c
            + h * (self.c_c * (2.0 - self.c_c) * self.mu_eff).sqrt() * &y_mean;
        let rank_mu = ys.iter().zip(&self.weights).fold(
            DMatrix::zeros(self.dimension, self.dimension),
            |acc, (y, w)| acc + *w * y * y.transpose(),
        );
        let delta_h = (1.0 - h) * self.c_c * (2.0 - self.c_c);
        self.covariance = (1.0 - self.c_1 - self.c_mu + self.c_1 * delta_h) * &self.covariance
            + self.c_1 * &self.p_c * self.p_c.transpose()
            + self.c_mu * rank_mu;
        self.sigma *= ((self.c_sigma / self.d_sigma) * (self.p_sigma.norm() / self.chi_n - 1.0))
            .min(1.0)
            .exp();
        self.decompose();
    }

    /// B and D from C, which is kept symmetric.
    fn decompose(&mut self) {
        let c = &self.covariance;
        self.covariance = 0.5 * (c + c.transpose());
        let eigen = SymmetricEigen::new(self.covariance.clone());
        self.b = eigen.eigenvectors;
        self.d = eigen.eigenvalues.map(|v| v.max(1e-20).sqrt());
    }

    /// The current mean of the distribution.
    pub fn mean(&self) -> Vec<f64> {
        self.mean.iter().copied().collect()
    }

    pub fn sigma(&self) -> f64 {
        self.sigma
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn shifted_sphere(x: &[f64]) -> f64 {
        x.iter()
            .enumerate()
            .map(|(i, v)| (v - 0.1 * i as f64 - 0.3).powi(2))
            .sum()
    }

    fn rosenbrock(x: &[f64]) -> f64 {
        x.windows(2)
            .map(|w| 100.0 * (w[1] - w[0] * w[0]).powi(2) + (1.0 - w[0]).powi(2))
            .sum()
    }

    fn minimise(f: fn(&[f64]) -> f64, start: &[f64], generations: usize, seed: u64) -> f64 {
        let mut search = Cmaes::new(start, 0.5, 10, seed);
        let mut best = f64::INFINITY;
        for _ in 0..generations {
            let samples = search.ask();
            let scores: Vec<f64> = samples.iter().map(|x| f(x)).collect();
            best = scores.iter().copied().fold(best, f64::min);
            search.tell(&scores);
        }
        best
    }

    /// Resampling into a constraint (here x0 >= 0.5) keeps the search
    /// working: every told sample is feasible and the constrained minimum
    /// (x0 = 0.5, x1 = 0.4) is found.
    #[test]
    fn redrawn_samples_satisfy_a_constraint_and_the_search_still_converges() {
        let mut search = Cmaes::new(&[0.9, 0.9], 0.5, 10, 3);
        let mut best = (f64::INFINITY, vec![]);
        for _ in 0..80 {
            let mut samples = search.ask();
            for (k, x) in samples.iter_mut().enumerate() {
                while x[0] < 0.5 {
                    *x = search.redraw(k);
                }
            }
            let scores: Vec<f64> = samples.iter().map(|x| shifted_sphere(x)).collect();
            for (x, &s) in samples.iter().zip(&scores) {
                assert!(x[0] >= 0.5);
                if s < best.0 {
                    best = (s, x.clone());
                }
            }
            search.tell(&scores);
        }
        assert!((best.1[0] - 0.5).abs() < 0.02, "{:?}", best.1);
        assert!((best.1[1] - 0.4).abs() < 0.02, "{:?}", best.1);
    }

    #[test]
    fn finds_the_minimum_of_a_shifted_sphere() {
        let best = minimise(shifted_sphere, &[2.0, -1.0, 0.5, 1.5], 150, 1);
        assert!(best < 1e-10, "{best}");
    }

    #[test]
    fn finds_the_valley_of_rosenbrock() {
        let best = minimise(rosenbrock, &[-1.0, 1.0, -0.5], 400, 7);
        assert!(best < 1e-6, "{best}");
    }

    #[test]
    fn the_same_seed_gives_the_same_samples() {
        let run = |seed| {
            let mut search = Cmaes::new(&[0.5, 0.5], 0.3, 6, seed);
            let first = search.ask();
            search.tell(&first.iter().map(|x| shifted_sphere(x)).collect::<Vec<_>>());
            search.ask()
        };
        assert_eq!(run(3), run(3));
        assert_ne!(run(3), run(4));
    }
}
