/* The rising quadratic spline from 0 at start to 1 at end (src/membership.rs). */
static inline double $p_s_curve(double x, double start, double end)
{
    double t;
    if (x <= start) return 0.0;
    if (x >= end) return 1.0;
    if (x <= 0.5 * (start + end)) {
        t = (x - start) / (end - start);
        return 2.0 * t * t;
    }
    t = (x - end) / (end - start);
    return 1.0 - 2.0 * t * t;
}

/* The membership of x in input term `term` (src/membership.rs, formula by formula). */
static inline double $p_membership(long term, double x)
{
    const double *p = &$p_term_param[term * 4];
    switch ($p_term_shape[term]) {
    case $P_SHAPE_GAUSSIAN: {
        double z = (x - p[0]) / p[1];
        return exp(-0.5 * z * z);
    }
    case $P_SHAPE_SIGMOID:
        return 1.0 / (1.0 + exp(-p[0] * (x - p[1])));
    case $P_SHAPE_TRIANGLE:
        if (x < p[0] || x > p[2]) return 0.0;
        if (x == p[1]) return 1.0;
        if (x < p[1]) return (x - p[0]) / (p[1] - p[0]);
        return (p[2] - x) / (p[2] - p[1]);
    case $P_SHAPE_TRAPEZOID:
        if (x < p[0] || x > p[3]) return 0.0;
        if (x < p[1]) return (x - p[0]) / (p[1] - p[0]);
        if (x <= p[2]) return 1.0;
        return (p[3] - x) / (p[3] - p[2]);
    case $P_SHAPE_ZSHAPE:
        return 1.0 - $p_s_curve(x, p[0], p[1]);
    case $P_SHAPE_SSHAPE:
        return $p_s_curve(x, p[0], p[1]);
    case $P_SHAPE_SINGLETON:
        return x == p[0] ? 1.0 : 0.0;
    default:
        return 0.0;
    }
}

/* Fuzzification and rule strengths (Engine::fire): 0, or $P_NAN_INPUT when
 * an input is NaN. Inputs are clamped to their universes. */
static inline int $p_fire(const double in[], double m[], double s[], unsigned char active[])
{
    long i, t, b, r;
    for (i = 0; i < $P_N_INPUTS; i++) {
        double x = in[i];
        if (isnan(x)) return $P_NAN_INPUT;
        if (x < $p_input_min[i]) x = $p_input_min[i];
        if (x > $p_input_max[i]) x = $p_input_max[i];
        for (t = (long)$p_input_first_term[i]; t < (long)$p_input_first_term[i + 1]; t++) {
            m[t] = $p_membership(t, x);
        }
    }
    $p_rule_strengths(m, s);
    for (b = 0; b < $P_N_BEHAVIOURS; b++) {
        double strongest = 0.0;
        for (r = (long)$p_behaviour_first_rule[b]; r < (long)$p_behaviour_first_rule[b + 1]; r++) {
            strongest = $p_max(strongest, s[r]);
        }
        active[b] = strongest >= $p_behaviour_threshold[b];
    }
    return $P_OK;
}

/* Whether behaviour b concludes on output o. */
static inline int $p_concludes(long b, long o)
{
    return $p_first_group[b * $P_N_OUTPUTS + o] != $p_first_group[b * $P_N_OUTPUTS + o + 1];
}

/* Every behaviour's clipping height per term group on output o:
 * h[b * $P_MAX_GROUPS + k] for its k-th group, the max of its rules' strengths. */
static inline void $p_heights(long o, const double s[], double h[])
{
    long b, g, r;
    for (b = 0; b < $P_N_BEHAVIOURS; b++) {
        long first = (long)$p_first_group[b * $P_N_OUTPUTS + o];
        long end = (long)$p_first_group[b * $P_N_OUTPUTS + o + 1];
        for (g = first; g < end; g++) {
            double height = 0.0;
            for (r = (long)$p_group_first_rule[g]; r < (long)$p_group_first_rule[g + 1]; r++) {
                height = $p_max(height, s[$p_group_rule[r]]);
            }
            h[b * $P_MAX_GROUPS + (g - first)] = height;
        }
    }
}

/* Behaviour b's aggregated set on output o at grid point j (eqs. 9, 10:
 * max over its groups of min(H, mu_B)), computed where it is needed instead
 * of stored, so that no grid-sized buffer is on the stack. */
static inline double $p_behaviour_set(long o, long b, const double h[], long j)
{
    long first = (long)$p_first_group[b * $P_N_OUTPUTS + o];
    long end = (long)$p_first_group[b * $P_N_OUTPUTS + o + 1];
    long len = (long)$p_grid_len[o];
    long g;
    double mu = 0.0;
    for (g = first; g < end; g++) {
        double height = h[b * $P_MAX_GROUPS + (g - first)];
        double sample;
        if (height <= 0.0) continue;
        sample = $p_samples[(long)$p_sample_start[o] + (long)$p_group_term[g] * len + j];
        mu = $p_max(mu, $p_min(sample, height));
    }
    return mu;
}
