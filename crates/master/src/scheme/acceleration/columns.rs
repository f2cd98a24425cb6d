//! The IQN-ILS difference columns: a ring of fixed-capacity slots, newest first, grouped by time
//! window so that whole windows age out. Storage is allocated once; pushing a column or retiring
//! a window moves indices only.

use super::Rescaling;
use std::collections::VecDeque;

pub struct Columns {
    n: usize,
    capacity: usize,
    /// Slot s of V (residual differences) and W (differences of H) is `[s * n..(s + 1) * n]`.
    v: Vec<f64>,
    w: Vec<f64>,
    /// The slot of the newest column; column i (0 = newest) is in slot (start + i) % capacity.
    start: usize,
    len: usize,
    /// How many of the newest columns belong to the window being iterated.
    current: usize,
    /// Column counts of the kept past windows, newest first.
    past: VecDeque<usize>,
}

impl Columns {
    /// Room for `windows` windows of at most `per_window` columns of length n, and the one being
    /// iterated.
    pub fn new(n: usize, windows: usize, per_window: usize) -> Columns {
        let capacity = ((windows + 1) * per_window).max(1);
        Columns {
            n,
            capacity,
            v: vec![0.0; capacity * n],
            w: vec![0.0; capacity * n],
            start: 0,
            len: 0,
            current: 0,
            past: VecDeque::with_capacity(windows + 1),
        }
    }

    pub fn len(&self) -> usize {
        self.len
    }

    fn range(&self, i: usize) -> std::ops::Range<usize> {
        let s = (self.start + i) % self.capacity;
        s * self.n..(s + 1) * self.n
    }

    /// Column i of V and of W, 0 the newest.
    pub fn get(&self, i: usize) -> (&[f64], &[f64]) {
        debug_assert!(i < self.len);
        let r = self.range(i);
        (&self.v[r.clone()], &self.w[r])
    }

    /// A new newest column of the current window, to be written by the caller. Full (more
    /// iterations than the settings allow for, which the engine never does) drops the oldest.
    pub fn push(&mut self) -> (&mut [f64], &mut [f64]) {
        if self.len == self.capacity {
            self.drop_oldest_column();
        }
        self.start = (self.start + self.capacity - 1) % self.capacity;
        self.len += 1;
        self.current += 1;
        let r = self.range(0);
        (&mut self.v[r.clone()], &mut self.w[r])
    }

    fn drop_oldest_column(&mut self) {
        self.len -= 1;
        match self.past.back_mut() {
            Some(1) => {
                self.past.pop_back();
            }
            Some(c) => *c -= 1,
            None => self.current -= 1,
        }
    }

    /// Drop the current window's columns (a window that was not accepted, or no reuse).
    pub fn drop_current(&mut self) {
        self.start = (self.start + self.current) % self.capacity;
        self.len -= self.current;
        self.current = 0;
    }

    /// The current window was accepted: keep it as the newest of at most `reuse` past windows.
    pub fn end_window(&mut self, reuse: usize) {
        if reuse == 0 {
            self.drop_current();
            return;
        }
        if self.current > 0 {
            self.past.push_front(self.current);
            self.current = 0;
            while self.past.len() > reuse {
                self.len -= self.past.pop_back().expect("a window");
            }
        }
    }

    pub fn clear(&mut self) {
        self.len = 0;
        self.current = 0;
        self.past.clear();
    }

    /// Re-express every stored column in the new space of z.
    pub fn rescale(&mut self, change: &Rescaling) {
        for i in 0..self.len {
            let r = self.range(i);
            change.apply(&mut self.v[r.clone()]);
            change.apply(&mut self.w[r]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn push(c: &mut Columns, value: f64) {
        let (v, w) = c.push();
        v[0] = value;
        w[0] = -value;
    }

    fn order(c: &Columns) -> Vec<f64> {
        (0..c.len()).map(|i| c.get(i).0[0]).collect()
    }

    /// Newest first across windows; the oldest window ages out whole; an unaccepted or unkept
    /// window leaves no column; the ring wraps around its slots.
    #[test]
    fn the_ring_keeps_windows_newest_first() {
        let mut c = Columns::new(1, 2, 3);
        push(&mut c, 1.0);
        push(&mut c, 2.0);
        c.end_window(2);
        push(&mut c, 3.0);
        assert_eq!(order(&c), [3.0, 2.0, 1.0]);
        assert_eq!(c.get(0).1[0], -3.0);
        c.end_window(2);
        for x in [4.0, 5.0, 6.0] {
            push(&mut c, x);
        }
        c.end_window(2);
        assert_eq!(order(&c), [6.0, 5.0, 4.0, 3.0], "window (1, 2) aged out");
        push(&mut c, 7.0);
        c.drop_current();
        assert_eq!(order(&c), [6.0, 5.0, 4.0, 3.0]);
        c.end_window(2);
        assert_eq!(
            order(&c),
            [6.0, 5.0, 4.0, 3.0],
            "an empty window is not kept"
        );
        for x in [8.0, 9.0, 10.0] {
            push(&mut c, x);
        }
        assert_eq!(order(&c), [10.0, 9.0, 8.0, 6.0, 5.0, 4.0, 3.0]);
        c.end_window(0);
        assert_eq!(order(&c), [6.0, 5.0, 4.0, 3.0], "reuse 0 keeps nothing new");
        c.rescale(&Rescaling::new(1, (2.0, 3.0)));
        assert_eq!(order(&c), [12.0, 10.0, 8.0, 6.0]);
        c.clear();
        assert_eq!(c.len(), 0);
    }

    /// More columns than the capacity: the oldest go first, window by window.
    #[test]
    fn a_full_ring_drops_the_oldest() {
        let mut c = Columns::new(2, 1, 2);
        push(&mut c, 1.0);
        c.end_window(1);
        for x in [2.0, 3.0, 4.0, 5.0] {
            push(&mut c, x);
        }
        assert_eq!(order(&c), [5.0, 4.0, 3.0, 2.0]);
        assert_eq!(c.get(0).0, [5.0, 0.0]);
        c.end_window(1);
        push(&mut c, 6.0);
        assert_eq!(order(&c), [6.0, 5.0, 4.0, 3.0]);
    }
}
