/* ---- Lexicographic fusion (src/engine/fusion.rs): the remaining set is a
 * bit per grid point. ---- */

static inline int $p_remains(const unsigned char remaining[], long j)
{
    return (remaining[j / 8] >> (j % 8)) & 1;
}

/* The grid index the tie-break picks from the non-empty remaining set. */
static inline long $p_tiebreak(long o, const unsigned char remaining[], long count)
{
    long len = (long)$p_grid_len[o];
    const double *grid = &$p_grid[$p_grid_start[o]];
    long j, seen = 0, best = -1;
    switch ($p_tiebreak_of[o]) {
    case $P_TIEBREAK_LARGEST:
        for (j = len - 1; j >= 0; j--) {
            if ($p_remains(remaining, j)) return j;
        }
        return 0;
    case $P_TIEBREAK_SMALLEST:
        for (j = 0; j < len; j++) {
            if ($p_remains(remaining, j)) return j;
        }
        return 0;
    case $P_TIEBREAK_MIDDLE:
        for (j = 0; j < len; j++) {
            if (!$p_remains(remaining, j)) continue;
            if (seen == (count - 1) / 2) return j;
            seen++;
        }
        return 0;
    default: /* smallest magnitude: on a magnitude tie the earlier (smaller) value stays. */
        for (j = 0; j < len; j++) {
            if (!$p_remains(remaining, j)) continue;
            if (best < 0 || fabs(grid[j]) < fabs(grid[best]) - $p_resolution[o]) best = j;
        }
        return best < 0 ? 0 : best;
    }
}

/* Per output, each behaviour in priority order keeps the remaining points
 * within the tolerance of its maximum there (eqs. 15, 17). */
static inline void $p_fuse(const double m[], const double s[], const unsigned char active[], double out[])
{
    unsigned char remaining[$P_REMAINING_BYTES];
    double h[$P_HEIGHT_SLOTS];
    long o, k, j;
    (void)m;
    for (o = 0; o < $P_N_OUTPUTS; o++) {
        long len = (long)$p_grid_len[o];
        long count = len;
        for (k = 0; k < $P_REMAINING_BYTES; k++) remaining[k] = 0;
        for (j = 0; j < len; j++) remaining[j / 8] |= (unsigned char)(1u << (j % 8));
        $p_heights(o, s, h);
        for (k = 0; k < $P_N_PRIORITY && count > 1; k++) {
            long b = (long)$p_priority[k];
            double best = 0.0, cutoff;
            if (!active[b] || !$p_concludes(b, o)) continue;
            for (j = 0; j < len; j++) {
                if ($p_remains(remaining, j)) best = $p_max(best, $p_behaviour_set(o, b, h, j));
            }
            if (best <= 0.0) continue;
            cutoff = best - $p_tolerance;
            for (j = 0; j < len; j++) {
                if ($p_remains(remaining, j) && !($p_behaviour_set(o, b, h, j) >= cutoff)) {
                    remaining[j / 8] &= (unsigned char)~(1u << (j % 8));
                    count--;
                }
            }
        }
        out[o] = $p_grid[$p_grid_start[o] + $p_tiebreak(o, remaining, count)];
    }
}
