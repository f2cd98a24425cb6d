//! The one rule by which every step loop lands on an end time: the uncoupled fluid run
//! ([`run_uncoupled`](crate::run_uncoupled)), the master's coupling loop (to `time.t_end`) and
//! the fluid FMU's sub-steps inside a communication step (to its end). Sharing it means the
//! fluid's validation runs step as the product does.

/// Relative distance to an end time under which a loop has arrived (the rounding of a sum of
/// steps).
pub const ARRIVED: f64 = 1e-12;

/// Relative slack by which a step may exceed the step rule and still be taken whole: a host
/// that follows `dt_next` asks for exactly the rule's step up to the rounding of `t + h`.
const ROUNDING: f64 = 1e-9;

/// Has a loop at `t` arrived at `end`?
pub fn arrived(t: f64, end: f64) -> bool {
    end - t <= ARRIVED * end.abs()
}

/// The step of a loop `remaining` before its end whose step rule allows `rule`: the whole
/// remainder when it fits (up to rounding); half of it when one rule step would leave less than
/// half a step (no sliver of a step at the end); the rule's step otherwise.
pub fn step_toward(remaining: f64, rule: f64) -> f64 {
    if remaining <= rule * (1.0 + ROUNDING) {
        remaining
    } else if remaining < 1.5 * rule {
        0.5 * remaining
    } else {
        rule
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_last_steps_are_never_a_sliver() {
        for rule in [1e-6, 0.01, 0.3] {
            for k in 1..400 {
                let end = rule * (0.05 + 0.0125 * f64::from(k));
                let (mut t, mut steps) = (0.0, Vec::new());
                while !arrived(t, end) {
                    let h = step_toward(end - t, rule);
                    assert!(h > 0.0 && h <= rule * (1.0 + ROUNDING), "{h} {rule}");
                    steps.push(h);
                    t += h;
                }
                assert!((t - end).abs() <= 4.0 * f64::EPSILON * end, "{t} {end}");
                if end > rule {
                    // every step is at least a quarter of the rule (half of a remainder that is
                    // at least half a step)
                    assert!(steps.iter().all(|&h| h >= 0.25 * rule), "{steps:?}");
                }
            }
        }
    }

    #[test]
    fn a_step_of_the_rule_up_to_rounding_is_taken_whole() {
        assert_eq!(step_toward(0.1 * (1.0 + 1e-12), 0.1), 0.1 * (1.0 + 1e-12));
        assert_eq!(step_toward(0.12, 0.1), 0.06);
        assert_eq!(step_toward(0.2, 0.1), 0.1);
    }
}
