//! Gauss–Legendre rules on [0, 1]: the one table the DP's step costs, its linear baseline, its
//! singular arcs and the exact model's segments all integrate with.
//!
//! Written out by hand: four small rules are shorter than a dependency, and the values must be
//! the same bits everywhere (a DP profile's energy and the exact model's are compared).

/// The most nodes a rule has.
pub const MAX_NODES: usize = 4;
const _: () = assert!(MAX_NODES == X4.len());

const X1: [f64; 1] = [0.5];
const W1: [f64; 1] = [1.0];
const X2: [f64; 2] = [0.211_324_865_405_187_1, 0.788_675_134_594_812_9];
const W2: [f64; 2] = [0.5, 0.5];
const X3: [f64; 3] = [0.112_701_665_379_258_3, 0.5, 0.887_298_334_620_741_7];
const W3: [f64; 3] = [5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0];
const X4: [f64; 4] = [
    0.069_431_844_202_973_71,
    0.330_009_478_207_571_9,
    0.669_990_521_792_428_1,
    0.930_568_155_797_026_3,
];
const W4: [f64; 4] = [
    0.173_927_422_568_726_93,
    0.326_072_577_431_273_07,
    0.326_072_577_431_273_07,
    0.173_927_422_568_726_93,
];

/// The `n`-point rule on [0, 1] (nodes, weights summing to 1); `n` above [`MAX_NODES`] gives
/// the 4-point rule, 0 the 1-point rule.
pub fn rule(n: usize) -> (&'static [f64], &'static [f64]) {
    match n {
        0 | 1 => (&X1, &W1),
        2 => (&X2, &W2),
        3 => (&X3, &W3),
        _ => (&X4, &W4),
    }
}

/// The 4-point rule as arrays (the DP's step quadrature unrolls over it).
pub const GL4: ([f64; 4], [f64; 4]) = (X4, W4);
/// The 3-point rule as arrays.
pub const GL3: ([f64; 3], [f64; 3]) = (X3, W3);
/// The 2-point rule as arrays.
pub const GL2: ([f64; 2], [f64; 2]) = (X2, W2);

#[cfg(test)]
mod tests {
    use super::rule;

    /// An n-point rule integrates x^k exactly for k < 2n: ∫₀¹ x^k dx = 1/(k+1).
    #[test]
    fn rules_are_exact_to_their_degree() {
        for n in 1..=4 {
            let (x, w) = rule(n);
            for k in 0..2 * n {
                let s: f64 = x.iter().zip(w).map(|(x, w)| w * x.powi(k as i32)).sum();
                assert!(
                    (s - 1.0 / (k as f64 + 1.0)).abs() < 1e-15,
                    "n {n}, k {k}: {s}"
                );
            }
            let k = 2 * n;
            let s: f64 = x.iter().zip(w).map(|(x, w)| w * x.powi(k as i32)).sum();
            assert!(
                (s - 1.0 / (k as f64 + 1.0)).abs() > 1e-6,
                "n {n} exact beyond 2n−1"
            );
        }
    }
}
