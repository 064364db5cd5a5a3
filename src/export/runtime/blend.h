/* ---- Blend fusion (src/engine/blend): weighted sets, combined and
 * defuzzified; nothing fired gives the grid point nearest to 0. ---- */

/* The set being defuzzified at grid point j: behaviour b's, or for b < 0
 * the combined max_b min(w_b, mu_b). */
static inline double $p_set(long o, long b, const double w[], const double h[], long j)
{
    long k;
    double combined = 0.0;
    if (b >= 0) return $p_behaviour_set(o, b, h, j);
    for (k = 0; k < $P_N_PRIORITY; k++) {
        long c = (long)$p_priority[k];
        if (w[c] > 0.0 && $p_concludes(c, o)) {
            combined = $p_max(combined, $p_min(w[c], $p_behaviour_set(o, c, h, j)));
        }
    }
    return combined;
}

/* One value for a set over output o's grid; 0 when the set is all zero. */
static inline int $p_defuzzify(long o, long b, const double w[], const double h[], double *value)
{
    long len = (long)$p_grid_len[o];
    const double *grid = &$p_grid[$p_grid_start[o]];
    long j, count = 0;
    /* Rust's f64 sum starts from -0.0. */
    double mass = -0.0, height = 0.0, sum = -0.0, cumulative = 0.0;
    for (j = 0; j < len; j++) mass += $p_set(o, b, w, h, j);
    if (mass <= 0.0) return 0;
    for (j = 0; j < len; j++) height = $p_max(height, $p_set(o, b, w, h, j));
    switch ($p_defuzzifier[o]) {
    case $P_DEFUZZIFY_CENTROID:
        for (j = 0; j < len; j++) sum += grid[j] * $p_set(o, b, w, h, j);
        *value = sum / mass;
        return 1;
    case $P_DEFUZZIFY_BISECTOR:
        for (j = 0; j < len; j++) {
            cumulative += $p_set(o, b, w, h, j);
            if (cumulative >= mass / 2.0) break;
        }
        *value = grid[j < len ? j : len - 1];
        return 1;
    case $P_DEFUZZIFY_MEAN_OF_MAXIMUM:
        sum = 0.0;
        for (j = 0; j < len; j++) {
            if ($p_set(o, b, w, h, j) >= height - $p_maximum_tolerance) {
                sum += grid[j];
                count++;
            }
        }
        *value = sum / (double)count;
        return 1;
    case $P_DEFUZZIFY_SMALLEST_OF_MAXIMUM:
        for (j = 0; j < len - 1; j++) {
            if ($p_set(o, b, w, h, j) >= height - $p_maximum_tolerance) break;
        }
        *value = grid[j];
        return 1;
    default: /* largest of maximum */
        for (j = len - 1; j > 0; j--) {
            if ($p_set(o, b, w, h, j) >= height - $p_maximum_tolerance) break;
        }
        *value = grid[j];
        return 1;
    }
}

/* The grid index nearest to 0, the smaller value on a tie. */
static inline long $p_nearest_zero(long o)
{
    const double *grid = &$p_grid[$p_grid_start[o]];
    long j, best = 0;
    for (j = 0; j < (long)$p_grid_len[o]; j++) {
        if (fabs(grid[j]) < fabs(grid[best])) best = j;
    }
    return best;
}

static inline void $p_fuse(const double m[], const double s[], const unsigned char active[], double out[])
{
    double w[$P_BEHAVIOUR_SLOTS];
    double h[$P_HEIGHT_SLOTS];
    long o, k, b;
    for (b = 0; b < $P_N_BEHAVIOURS; b++) w[b] = 0.0;
    for (k = 0; k < $P_N_PRIORITY; k++) {
        b = (long)$p_priority[k];
        w[b] = active[b] ? $p_context(b, m) : 0.0;
    }
    for (o = 0; o < $P_N_OUTPUTS; o++) {
        double value = 0.0;
        int found;
        $p_heights(o, s, h);
        if ($P_COMBINE_SETS) {
            found = $p_defuzzify(o, -1, w, h, &value);
        } else {
            double sum = 0.0, total = 0.0, v = 0.0;
            for (k = 0; k < $P_N_PRIORITY; k++) {
                b = (long)$p_priority[k];
                if (w[b] > 0.0 && $p_concludes(b, o) && $p_defuzzify(o, b, w, h, &v)) {
                    sum += w[b] * v;
                    total += w[b];
                }
            }
            found = total > 0.0;
            if (found) value = sum / total;
        }
        out[o] = found ? value : $p_grid[$p_grid_start[o] + $p_nearest_zero(o)];
    }
}
