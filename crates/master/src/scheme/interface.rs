//! The interface data between steps ([`Interface`]: the values of t_{i-1}, t_i, the predictions
//! and the answers for t_{i+1}, the estimates the first guesses are extrapolated from) and the
//! input polynomials the schemes build from them.

use super::Input;

/// The interface data of t_{i-1}, t_i and t_{i+1} that every scheme reads and writes.
pub(super) struct Interface {
    /// x and y at t_i (after [`Engine::start`] or an accepted step: the participants' answers).
    pub(super) x: Vec<f64>,
    pub(super) y: Vec<f64>,
    pub(super) x_prev: Vec<f64>,
    pub(super) y_prev: Vec<f64>,
    /// Size of the previous step (0 before the first: no extrapolation yet).
    pub(super) h_prev: f64,
    /// The predictions for t_{i+1}.
    pub(super) x_pred: Vec<f64>,
    pub(super) y_pred: Vec<f64>,
    /// The answers for t_{i+1}.
    pub(super) x_new: Vec<f64>,
    pub(super) y_new: Vec<f64>,
    /// The best estimate of x at t_i, t_{i-1} and t_{i+1} (being accepted) that the
    /// predictions extrapolate: x itself, except after an implicit window whose acceleration
    /// estimates the fixed point beyond its last answer (iqn_jacobian: the answer of a window
    /// accepted within the tolerance still carries the guess's error times dH/dx, and linear
    /// extrapolation through such answers amplifies it from window to window).
    pub(super) x_fit: Vec<f64>,
    pub(super) x_fit_prev: Vec<f64>,
    pub(super) x_fit_new: Vec<f64>,
    /// The estimate at t_{i-2} and the size of the step before the previous (0 before the
    /// second), for the quadratic prediction.
    pub(super) x_fit_prev2: Vec<f64>,
    pub(super) h_prev2: f64,
    /// Order 2: the linear and the quadratic prediction of this step, and whether the quadratic
    /// one predicted the last step's estimate better (then it is the first guess).
    pub(super) x_pred_lin: Vec<f64>,
    pub(super) x_pred_quad: Vec<f64>,
    pub(super) quadratic: bool,
}

impl Interface {
    pub(super) fn new(nx: usize, ny: usize) -> Interface {
        Interface {
            x: vec![0.0; nx],
            y: vec![0.0; ny],
            x_prev: vec![0.0; nx],
            y_prev: vec![0.0; ny],
            h_prev: 0.0,
            x_pred: vec![0.0; nx],
            y_pred: vec![0.0; ny],
            x_new: vec![0.0; nx],
            y_new: vec![0.0; ny],
            x_fit: vec![0.0; nx],
            x_fit_prev: vec![0.0; nx],
            x_fit_new: vec![0.0; nx],
            x_fit_prev2: vec![0.0; nx],
            h_prev2: 0.0,
            x_pred_lin: vec![0.0; nx],
            x_pred_quad: vec![0.0; nx],
            quadratic: false,
        }
    }

    /// Predict both inputs for a step of h.
    pub(super) fn predict(&mut self, order: u8, h: f64) {
        let hs = (h, self.h_prev, self.h_prev2);
        let x_past = [&self.x_fit[..], &self.x_fit_prev, &self.x_fit_prev2];
        if order == 2 {
            predict(1, hs, x_past, &mut self.x_pred_lin);
            predict(2, hs, x_past, &mut self.x_pred_quad);
            let best = if self.quadratic {
                &self.x_pred_quad
            } else {
                &self.x_pred_lin
            };
            self.x_pred.copy_from_slice(best);
        } else {
            predict(order, hs, x_past, &mut self.x_pred);
        }
        // The pressure's third value is not kept: at most linear.
        let y_past = [&self.y[..], &self.y_prev, &self.y_prev];
        predict(order.min(1), hs, y_past, &mut self.y_pred);
    }

    /// Accept the step of h: shift t_i -> t_{i-1}, t_{i+1} -> t_i. `fitted`: the step left its
    /// estimate of x in `x_fit_new`; otherwise the estimate is the answer.
    pub(super) fn accept(&mut self, h: f64, fitted: bool) {
        if !fitted {
            self.x_fit_new.copy_from_slice(&self.x_new);
        }
        let miss = |p: &[f64]| {
            p.iter()
                .zip(&self.x_fit_new)
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
        };
        self.quadratic = self.h_prev > 0.0 && miss(&self.x_pred_quad) < miss(&self.x_pred_lin);
        std::mem::swap(&mut self.x_fit_prev2, &mut self.x_fit_prev);
        std::mem::swap(&mut self.x_fit_prev, &mut self.x_fit);
        self.h_prev2 = self.h_prev;
        std::mem::swap(&mut self.x_fit, &mut self.x_fit_new);
        std::mem::swap(&mut self.x_prev, &mut self.x);
        std::mem::swap(&mut self.x, &mut self.x_new);
        std::mem::swap(&mut self.y_prev, &mut self.y);
        std::mem::swap(&mut self.y, &mut self.y_new);
        self.h_prev = h;
    }
}

/// Predict the step-end value of an input from its values at t_i, t_{i-1}, t_{i-2} (`past`)
/// with the step sizes `(h, h_prev, h_prev2)`: order 0 the value at t_i, 1 linear extrapolation
/// through t_{i-1} and t_i, 2 the parabola through all three (Lagrange on the uneven steps). An
/// order falls back to the highest the history allows.
pub(super) fn predict(order: u8, (h, h1, h2): (f64, f64, f64), past: [&[f64]; 3], out: &mut [f64]) {
    let [now, prev, prev2] = past;
    if order >= 2 && h1 > 0.0 && h2 > 0.0 {
        let c0 = (h + h1) * (h + h1 + h2) / (h1 * (h1 + h2));
        let c1 = -h * (h + h1 + h2) / (h1 * h2);
        let c2 = h * (h + h1) / ((h1 + h2) * h2);
        for (((o, a), b), c) in out.iter_mut().zip(now).zip(prev).zip(prev2) {
            *o = c0 * a + c1 * b + c2 * c;
        }
    } else if order >= 1 && h1 > 0.0 {
        for ((o, a), b) in out.iter_mut().zip(now).zip(prev) {
            *o = a + h * (a - b) / h1;
        }
    } else {
        out.copy_from_slice(now);
    }
}

/// The input polynomial of an input predicted (lagged).
pub(super) fn lagged<'a>(order: u8, h_prev: f64, now: &'a [f64], pred: &'a [f64]) -> Input<'a> {
    if order == 1 && h_prev > 0.0 {
        Input::Linear {
            start: now,
            end: pred,
        }
    } else {
        Input::Held(now)
    }
}

/// The input polynomial of an input computed for the step.
pub(super) fn computed<'a>(order: u8, now: &'a [f64], new: &'a [f64]) -> Input<'a> {
    if order == 1 {
        Input::Linear {
            start: now,
            end: new,
        }
    } else {
        Input::Held(new)
    }
}
