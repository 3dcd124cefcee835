//! Warm starts across horizons (thesis 6.16-6.19): a solution of the NLP at
//! one horizon moved one element on into the NLP of the same scenario at
//! another. Adaptive horizons switch between NLPs built once per horizon
//! (the scatter plans are per horizon, the kernels shared), so the switch
//! itself is a choice of NLP; this is the start it solves from.

use super::CollocatedNlp;
use crate::solve::WarmStart;

/// Where each item of an NLP sits: per element its items in order, and the
/// items of no element in order.
struct Members {
    elements: Vec<Vec<usize>>,
    free: Vec<usize>,
}

impl Members {
    fn of(elem: &[Option<usize>], horizon: usize) -> Members {
        let mut elements = vec![Vec::new(); horizon];
        let mut free = Vec::new();
        for (i, e) in elem.iter().enumerate() {
            match e {
                Some(e) => elements[*e].push(i),
                None => free.push(i),
            }
        }
        Members { elements, free }
    }

    /// Item r of element e, or of the last element when e is past the end.
    fn at(&self, e: usize, r: usize) -> Option<usize> {
        let last = self.elements.len().checked_sub(1)?;
        self.elements[e.min(last)].get(r).copied()
    }
}

/// For each item of `to`: the item of `from` one element later (element e
/// takes `from`'s e + 1, past its end its last element's), items of no
/// element by their order; None where `from` has no such item. With `to`
/// and `from` the same NLP, the receding-horizon shift (`shift_map`).
pub(super) fn transfer_map(
    to: &[Option<usize>],
    to_horizon: usize,
    from: &[Option<usize>],
    from_horizon: usize,
) -> Vec<Option<usize>> {
    let mine = Members::of(to, to_horizon);
    let theirs = Members::of(from, from_horizon);
    let mut map = vec![None; to.len()];
    for (e, items) in mine.elements.iter().enumerate() {
        for (r, &i) in items.iter().enumerate() {
            map[i] = theirs.at(e + 1, r);
        }
    }
    for (r, &i) in mine.free.iter().enumerate() {
        map[i] = theirs.free.get(r).copied();
    }
    map
}

fn pick(map: &[Option<usize>], values: &[f64], default: impl Fn(usize) -> f64) -> Vec<f64> {
    map.iter()
        .enumerate()
        .map(|(i, j)| match j.and_then(|j| values.get(j)) {
            Some(v) => *v,
            None => default(i),
        })
        .collect()
}

impl CollocatedNlp {
    /// A solution `w` of `prev` (the same scenario at another horizon),
    /// shifted one element into this NLP from the measured state `x0`:
    /// element e takes `prev`'s element e + 1 (its states, algebraics,
    /// controls, slacks and multipliers); elements past `prev`'s end repeat
    /// its last (the caller puts the LQR tail in them,
    /// [`set_element`](Self::set_element)); x_0 and the terminal parts keep
    /// theirs. With `prev`'s horizon equal to this one's, the receding-horizon
    /// shift.
    pub fn shifted_from(&self, prev: &CollocatedNlp, w: &WarmStart, x0: &[f64]) -> WarmStart {
        let (ne, pe) = (self.spec.horizon, prev.spec.horizon);
        let vars = transfer_map(&self.var_elem, ne, &prev.var_elem, pe);
        let rows = transfer_map(&self.row_elem, ne, &prev.row_elem, pe);
        let mut x = pick(&vars, &w.x, |i| self.x_init[i]);
        self.with_parameters(&mut x, x0);
        WarmStart {
            x,
            lambda: pick(&rows, &w.lambda, |_| 0.0),
            z_lower: pick(&vars, &w.z_lower, |_| 0.0),
            z_upper: pick(&vars, &w.z_upper, |_| 0.0),
        }
    }

    /// Element e of the point `x`: its states from `start` to `end` (linear
    /// in time at the collocation points), its algebraics (controller order)
    /// and its controls (every piece) held. For warm-start tails simulated
    /// elsewhere.
    pub fn set_element(
        &self,
        x: &mut [f64],
        e: usize,
        start: &[f64],
        end: &[f64],
        algebraics: &[f64],
        controls: &[f64],
    ) {
        let l = self.layout;
        if e >= self.spec.horizon {
            return;
        }
        for s in 0..l.nx.min(start.len()).min(end.len()) {
            for j in 1..=l.kk {
                let t = self.radau.tau[j - 1];
                x[l.xv(e, j, s)] = start[s] + t * (end[s] - start[s]);
            }
        }
        for (a, v) in algebraics.iter().enumerate().take(l.nz) {
            for k in 0..l.kk {
                x[l.zv(e, k, a)] = *v;
            }
        }
        for (c, v) in controls.iter().enumerate().take(l.nu) {
            for piece in 0..l.ku {
                x[l.uv(e, piece, c)] = *v;
            }
        }
    }

    /// The states z_0..z_N of a point (element ends), per state.
    pub fn state_profile(&self, x: &[f64]) -> Vec<Vec<f64>> {
        self.trajectory(x).0.into_iter().map(|(_, s)| s).collect()
    }

    /// Where stage j sits in a point: the variables of its state z_j (the
    /// initial state for j = 0, element j − 1's end after) and of element
    /// j's control values. None past the horizon.
    pub fn stage_indices(&self, j: usize) -> Option<(Vec<usize>, std::ops::Range<usize>)> {
        if j >= self.spec.horizon {
            return None;
        }
        let (nx, kk) = (self.layout.nx, self.radau.k);
        let states = match j {
            0 => (0..nx).collect(),
            _ => (0..nx).map(|s| self.layout.xv(j - 1, kk, s)).collect(),
        };
        Some((states, self.layout.controls(j)))
    }

    /// The same scenario's NLP at horizon `n`: the same setpoint, terminal
    /// conditions, fixed inputs and initial state (they live in the spec),
    /// the kernels shared; only the scatter plans are made anew.
    pub fn with_horizon(&self, n: usize) -> Result<CollocatedNlp, super::TranscribeError> {
        let mut spec = self.spec.clone();
        spec.horizon = n;
        let code = self.code();
        let mut nlp = CollocatedNlp::new(&code, spec)?;
        if let Some(bound) = self.stabilizing_bound() {
            nlp.set_stabilizing_bound(Some(bound));
        }
        Ok(nlp)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_map_takes_the_next_element_and_repeats_the_last() {
        // Two items per element, one free item before and one after.
        let elems = |n: usize| {
            let mut v = vec![None];
            for e in 0..n {
                v.extend([Some(e), Some(e)]);
            }
            v.push(None);
            v
        };
        // Growing from 2 elements to 3: element 0 takes 1, 1 and 2 repeat 1.
        let map = transfer_map(&elems(3), 3, &elems(2), 2);
        assert_eq!(
            map,
            vec![
                Some(0),
                Some(3),
                Some(4),
                Some(3),
                Some(4),
                Some(3),
                Some(4),
                Some(5)
            ]
        );
        // Shrinking from 3 to 1: element 0 takes 1; the free items keep theirs.
        let map = transfer_map(&elems(1), 1, &elems(3), 3);
        assert_eq!(map, vec![Some(0), Some(3), Some(4), Some(7)]);
    }
}
