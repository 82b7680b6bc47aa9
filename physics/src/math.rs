//! Elementary functions the right-hand side calls in every stage.

/// tanh through one `exp`. The C library's tanh goes through expm1 and took about 3x as long
/// (it is called twice in each of the plant's five stages per step); this one is exact to a few
/// units in the last place of 1 in absolute terms, which is what a force F tanh(v / v_eps)
/// needs (its relative error near 0 does not matter there).
#[inline]
pub fn tanh(x: f64) -> f64 {
    // tanh(19) = 1 - 6e-17: 1 in double precision.
    if x.abs() > 19.0 {
        return x.signum();
    }
    let e = (2.0 * x).exp();
    (e - 1.0) / (e + 1.0)
}

#[cfg(test)]
mod tests {
    #[test]
    fn agrees_with_the_library_tanh_in_absolute_terms() {
        let mut worst = 0.0f64;
        for k in -400_000..=400_000 {
            let x = k as f64 * 5e-5;
            worst = worst.max((super::tanh(x) - x.tanh()).abs());
        }
        for x in [1e-300, 1e-12, 18.99, 19.01, 700.0, 1e300, f64::INFINITY] {
            assert!((super::tanh(x) - x.tanh()).abs() < 1e-15, "{x}");
            assert!((super::tanh(-x) + x.tanh()).abs() < 1e-15, "{x}");
        }
        assert!(worst < 1e-15, "{worst}");
        assert!(super::tanh(f64::NAN).is_nan());
    }
}
