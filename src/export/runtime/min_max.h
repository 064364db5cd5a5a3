/* ---- The engine: bbfm's dense pass (src/engine), the same operations in
 * the same order, so that the doubles come out bit for bit the same. ---- */

/* Rust's f64::min and f64::max: when one argument is NaN, the other. */
static inline double $p_min(double a, double b)
{
    if (isnan(a)) return b;
    if (isnan(b)) return a;
    return b < a ? b : a;
}

static inline double $p_max(double a, double b)
{
    if (isnan(a)) return b;
    if (isnan(b)) return a;
    return b > a ? b : a;
}

