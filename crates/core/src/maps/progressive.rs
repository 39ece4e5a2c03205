//! Iso-value maps computed adaptively, coarse to fine, by hierarchical
//! cubic interpolation.
//!
//! Level `k` of the map is the lattice `L_k` of the pixels whose column is
//! a multiple of the stride `s_k = S/2^k` (or the last column), and likewise
//! for rows; `L_0` has stride `FIRST_STRIDE`, the last level stride 1 (every
//! pixel). A pixel new at level `k + 1` is *predicted* from `L_k` by cubic
//! Lagrange interpolation (4 lattice points along its row or column, 4×4
//! around a cell centre; fewer at the edges of the map). `L_0` and `L_1` are
//! computed. From then on, a cell of `L_k` is *active* when its new points
//! were computed and one of them differed from its prediction (its
//! *surplus*) by more than [`SURPLUS_TOL`]: only the new points of active
//! cells are computed at the next level, every other pixel is predicted.
//!
//! For an index smooth at the pixel scale the surplus shrinks about 16-fold
//! per level (the error of cubic interpolation goes with the fourth power of
//! the step), so a cell whose surplus is below the tolerance predicts its
//! finer points better still; along the kinks of an index (class boundaries
//! for the area ratio, switches of the maximising configuration for max
//! K⁻¹) the surplus stays large and the lattice is computed down to the
//! pixel. For the area ratio, whose kinks are on the class boundaries, cells
//! crossing a boundary of the (cheap, analytic) classification stay active
//! too: at a coarse lattice a thin class region can lie between the
//! samples, invisible to the surplus (a 48×40 map was 1.5e-2 off). Pixels that are not valid manipulators are `NaN`: cells touching
//! them stay active. Accuracy and savings are checked against direct maps
//! in the tests below.
//!
//! A caller (a pool of workers, a rayon loop) hands out the pixels of
//! [`Progressive::order`] in chunks up to [`Progressive::available`] and
//! stores the answers with [`Progressive::set`]; when the last pixel of a
//! level arrives, the next level is planned and `available` grows. The
//! picture is complete (interpolated) after the first level and sharpens
//! level by level; cancelling is simply not asking for more.

use crate::classify::{classify, Topology};
use crate::error::{Error, Result};
use crate::maps::{Grid, MapIndex};

/// Largest surplus (computed minus predicted value) of a cell that stops
/// its refinement (the maps' tolerance is 1e-3).
pub const SURPLUS_TOL: f64 = 3e-4;

/// Cells of this stride or more that cross a class boundary are refined
/// (area ratio); finer cells rely on the surplus alone. (Refining every
/// boundary down to the pixel computed 9150 of the 200×162 pixels instead
/// of 6500, for errors 1.7e-4 instead of 2.4e-4; from stride 8 rather than
/// 16, 10–13 % more pixels for the same worst errors on three 200×162
/// maps, r2 = 0, 0.5, 1: 3.1e-4, 5.4e-4, 6.8e-4.)
const CLASS_STRIDE: usize = 16;

/// Pixels new inside cells of this stride or less start max K⁻¹ from
/// their cell corners' maxima (see [`Progressive::hints`]).
pub const HINT_STRIDE: usize = 4;

/// At most this many hints for one pixel: all of its cell's four corners'
/// (3 each). Capping at 6, best ranks first, was tried: at r2 = 0 a pixel
/// then missed a maximum by 2.5e-3 (worse than the full search).
const MAX_CELL_HINTS: usize = 12;

/// Cells of this stride or less may be filled linearly beside a kink (see
/// `Progressive::linear_fill`).
const LINEAR_STRIDE: usize = 4;

/// Stride of the first level (pixels).
const FIRST_STRIDE: usize = 16;

/// State of one pixel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Px {
    /// Nothing final yet.
    Unknown,
    /// In the order, value not arrived yet.
    Requested,
    /// Computed exactly.
    Computed,
    /// Predicted (final).
    Predicted,
}

/// The lattice positions of stride `s` on `0..n`: multiples of `s` and the
/// last index.
fn lattice(n: usize, s: usize) -> Vec<usize> {
    let mut v: Vec<usize> = (0..n).step_by(s).collect();
    if *v.last().unwrap_or(&0) != n - 1 {
        v.push(n - 1);
    }
    v
}

/// Lagrange interpolation at `x` through the finite points among `pts`
/// (abscissa, value); `NaN` when fewer than two are finite.
fn lagrange(pts: &[(f64, f64)], x: f64) -> f64 {
    let finite: Vec<(f64, f64)> = pts.iter().copied().filter(|p| p.1.is_finite()).collect();
    if finite.len() < 2 {
        return f64::NAN;
    }
    let mut sum = 0.0;
    for (k, &(xk, yk)) in finite.iter().enumerate() {
        let mut w = 1.0;
        for (l, &(xl, _)) in finite.iter().enumerate() {
            if l != k {
                w *= (x - xl) / (xk - xl);
            }
        }
        sum += w * yk;
    }
    sum
}

/// Up to four lattice indices around the interval `[a, a + 1]` of a lattice
/// of `len` positions: `a − 1 ..= a + 2`, clipped.
fn stencil(a: usize, len: usize) -> std::ops::Range<usize> {
    a.saturating_sub(1)..(a + 3).min(len)
}

/// An iso-value map filled adaptively (see the module documentation).
#[derive(Debug, Clone)]
pub struct Progressive {
    /// The grid.
    pub grid: Grid,
    /// Index computed.
    pub index: MapIndex,
    /// `r2` of the map.
    pub r2: f64,
    /// Values, row-major from the top-left: computed, predicted, or (before
    /// the end) provisional; `NaN` = not a valid manipulator.
    pub values: Vec<f64>,
    state: Vec<Px>,
    /// The pixel is a valid manipulator.
    valid: Vec<bool>,
    /// Topology class per pixel, for the area ratio: its kinks lie on the
    /// class boundaries, which are refined down to the pixel.
    classes: Option<Vec<Option<Topology>>>,
    /// Per pixel, the local maxima of K⁻¹ on the joint torus found there
    /// (max K⁻¹ only): the hints of the finer pixels around it.
    peaks: Option<Vec<Vec<[f64; 2]>>>,
    order: Vec<(u32, u32)>,
    /// Pixels of `order` whose value has arrived.
    arrived: usize,
    /// The current level `k` (its lattice `L_k` is final once the level's
    /// requests have arrived).
    level: usize,
    /// Strides of the levels, `S, S/2, …, 1`.
    strides: Vec<usize>,
    /// Active cells of `L_level`, row-major over its cells.
    active: Vec<bool>,
    first_level: usize,
    resolved: usize,
}

impl Progressive {
    /// Prepares the map and requests the first two levels; nothing is
    /// computed yet.
    pub fn new(grid: Grid, index: MapIndex, r2: f64) -> Result<Progressive> {
        if !r2.is_finite() || r2 < 0.0 {
            return Err(Error::Negative {
                name: "r2",
                value: r2,
            });
        }
        let (w, h) = (grid.w, grid.h);
        let mut strides = vec![FIRST_STRIDE];
        while *strides.last().unwrap_or(&1) > 1 {
            let s = strides[strides.len() - 1] / 2;
            strides.push(s);
        }
        let valid = (0..w * h)
            .map(|k| {
                let (d3, d4) = grid.at(k % w, k / w);
                crate::params::Manipulator::new(d3, d4, r2).is_ok()
            })
            .collect();
        let classes = (index == MapIndex::Prop4).then(|| {
            (0..w * h)
                .map(|k| {
                    let (d3, d4) = grid.at(k % w, k / w);
                    crate::params::Manipulator::new(d3, d4, r2)
                        .ok()
                        .map(|m| classify(&m).wt)
                })
                .collect()
        });
        let peaks = (index == MapIndex::KinvMax).then(|| vec![Vec::new(); w * h]);
        let mut p = Progressive {
            grid,
            index,
            r2,
            values: vec![f64::NAN; w * h],
            state: vec![Px::Unknown; w * h],
            valid,
            classes,
            peaks,
            order: Vec::new(),
            arrived: 0,
            level: 0,
            strides,
            active: Vec::new(),
            first_level: 0,
            resolved: 0,
        };
        // L_0, then every cell of L_0 active: L_1 is computed too
        let (xs, ys) = p.lattices(0);
        for &j in &ys {
            for &i in &xs {
                p.request(i, j);
            }
        }
        p.first_level = p.order.len();
        p.active = vec![true; (xs.len().max(2) - 1) * (ys.len().max(2) - 1)];
        p.request_level();
        Ok(p)
    }

    /// Every pixel requested so far, `(i, j)`, in order; grows when a level
    /// completes.
    pub fn order(&self) -> &[(u32, u32)] {
        &self.order
    }

    /// How many pixels of [`Progressive::order`] may be handed out now.
    pub fn available(&self) -> usize {
        self.order.len()
    }

    /// Number of pixels of the first level (the coarse picture).
    pub fn coarse_len(&self) -> usize {
        self.first_level
    }

    /// Values arrived so far (exact evaluations).
    pub fn computed(&self) -> usize {
        self.arrived
    }

    /// `true` once every pixel is computed or predicted.
    pub fn is_done(&self) -> bool {
        self.resolved == self.state.len()
    }

    /// Fraction of the pixels final (computed or predicted), in `[0, 1]`.
    pub fn progress(&self) -> f64 {
        self.resolved as f64 / self.state.len().max(1) as f64
    }

    /// What the evaluation of `order()[k]` may start from: for max K⁻¹ at
    /// the fine levels (stride ≤ [`HINT_STRIDE`]), the local maxima found
    /// at the computed corners of the lattice cell it lies in (see
    /// [`crate::indices::kinv_max_map_from`]); empty otherwise (a full
    /// search).
    pub fn hints(&self, k: usize) -> Vec<[f64; 2]> {
        let (Some(peaks), Some(&(i, j))) = (&self.peaks, self.order.get(k)) else {
            return Vec::new();
        };
        if k < self.first_level || self.strides[self.level] > HINT_STRIDE {
            return Vec::new();
        }
        let (i, j) = (i as usize, j as usize);
        let (xs, ys) = self.lattices(self.level);
        let a = xs.partition_point(|&x| x <= i).saturating_sub(1);
        let b = ys.partition_point(|&y| y <= j).saturating_sub(1);
        let mut corners: Vec<&[[f64; 2]]> = Vec::with_capacity(4);
        for &y in &ys[b..(b + 2).min(ys.len())] {
            for &x in &xs[a..(a + 2).min(xs.len())] {
                let at = self.at(x, y);
                if self.state[at] != Px::Computed || peaks[at].is_empty() {
                    // a corner without its maxima: search afresh
                    return Vec::new();
                }
                corners.push(&peaks[at]);
            }
        }
        // each corner's best first, then their second best, …, without
        // duplicates (θ3 wrapped), at most MAX_CELL_HINTS
        let mut out: Vec<[f64; 2]> = Vec::new();
        let deepest = corners.iter().map(|c| c.len()).max().unwrap_or(0);
        for rank in 0..deepest {
            for p in corners.iter().filter_map(|c| c.get(rank)) {
                let seen = out.iter().any(|q| crate::indices::same_maximum(q, p));
                if out.len() < MAX_CELL_HINTS && !seen {
                    out.push(*p);
                }
            }
        }
        out
    }

    /// [`Progressive::set`] with the local maxima found at the pixel (the
    /// hints of its finer neighbours; ignored for indices other than max
    /// K⁻¹).
    pub fn set_with_peaks(&mut self, k: usize, v: f64, found: Vec<[f64; 2]>) -> Result<bool> {
        if let (Some(peaks), Some(&(i, j))) = (&mut self.peaks, self.order.get(k)) {
            let at = j as usize * self.grid.w + i as usize;
            if self.state[at] == Px::Requested {
                peaks[at] = found;
            }
        }
        self.set(k, v)
    }

    /// Evaluates `order()[k]` from its [`Progressive::hints`]: the value
    /// and the maxima found (max K⁻¹), or the value alone.
    pub fn evaluate(&self, k: usize) -> (f64, Vec<[f64; 2]>) {
        let Some(&(i, j)) = self.order.get(k) else {
            return (f64::NAN, Vec::new());
        };
        let (d3, d4) = self.grid.at(i as usize, j as usize);
        self.index.value_from(d3, d4, self.r2, &self.hints(k))
    }

    /// Stores the value of `order()[k]`. Returns `true` when this completed
    /// a level (the next one is planned, or the map is done). Values for
    /// unknown positions, or twice for one pixel, are refused.
    pub fn set(&mut self, k: usize, v: f64) -> Result<bool> {
        let Some(&(i, j)) = self.order.get(k) else {
            return Err(Error::InvalidGrid(format!(
                "value for pixel {k} of a {}-pixel plan",
                self.order.len()
            )));
        };
        let at = j as usize * self.grid.w + i as usize;
        if self.state[at] != Px::Requested {
            return Err(Error::InvalidGrid(format!("pixel ({i}, {j}) set twice")));
        }
        self.state[at] = Px::Computed;
        self.values[at] = v;
        self.arrived += 1;
        self.resolved += 1;
        if self.arrived == self.first_level && self.level == 0 {
            // the coarse lattice is complete: a complete (rough) picture
            self.paint_provisional();
        }
        if self.arrived < self.order.len() {
            return Ok(false);
        }
        self.advance_levels();
        Ok(true)
    }

    /// Lattice positions `(columns, rows)` of level `k`.
    fn lattices(&self, k: usize) -> (Vec<usize>, Vec<usize>) {
        let s = self.strides[k];
        (lattice(self.grid.w, s), lattice(self.grid.h, s))
    }

    fn at(&self, i: usize, j: usize) -> usize {
        j * self.grid.w + i
    }

    fn request(&mut self, i: usize, j: usize) {
        let at = self.at(i, j);
        if self.state[at] == Px::Unknown {
            self.state[at] = Px::Requested;
            self.order.push((i as u32, j as u32));
        }
    }

    /// The new points of level `level + 1` inside cell `(a, b)` of
    /// `L_level`: edge midpoints and centre, those that exist.
    fn new_points(&self, xs: &[usize], ys: &[usize], a: usize, b: usize) -> Vec<(usize, usize)> {
        let s = self.strides[self.level + 1];
        let mid = |lo: usize, hi: usize| {
            let m = lo + s;
            (m < hi).then_some(m)
        };
        let (x0, x1) = (xs[a], xs[(a + 1).min(xs.len() - 1)]);
        let (y0, y1) = (ys[b], ys[(b + 1).min(ys.len() - 1)]);
        let (xm, ym) = (mid(x0, x1), mid(y0, y1));
        let mut out = Vec::with_capacity(5);
        if let Some(xm) = xm {
            out.extend([(xm, y0), (xm, y1)]);
        }
        if let Some(ym) = ym {
            out.extend([(x0, ym), (x1, ym)]);
        }
        if let (Some(xm), Some(ym)) = (xm, ym) {
            out.push((xm, ym));
        }
        out
    }

    /// Requests the new points of the active cells of the current level.
    fn request_level(&mut self) {
        if self.level + 1 >= self.strides.len() {
            return;
        }
        let (xs, ys) = self.lattices(self.level);
        let ncols = xs.len().max(2) - 1;
        for b in 0..ys.len().max(2) - 1 {
            for a in 0..ncols {
                if self.active[b * ncols + a] {
                    for (i, j) in self.new_points(&xs, &ys, a, b) {
                        self.request(i, j);
                    }
                }
            }
        }
    }

    /// The cubic prediction of a point `(i, j)` new at level `level + 1`
    /// from the lattice of the current level.
    fn predict(&self, xs: &[usize], ys: &[usize], i: usize, j: usize) -> f64 {
        let col = xs.binary_search(&i);
        let row = ys.binary_search(&j);
        let along_row = |j: usize, i: usize| {
            // i between xs[a] and xs[a + 1]
            let a = xs.partition_point(|&x| x < i) - 1;
            let pts: Vec<(f64, f64)> = stencil(a, xs.len())
                .map(|q| (xs[q] as f64, self.values[self.at(xs[q], j)]))
                .collect();
            lagrange(&pts, i as f64)
        };
        match (col, row) {
            // on a lattice row, between two columns
            (Err(_), Ok(_)) => along_row(j, i),
            // on a lattice column, between two rows
            (Ok(_), Err(_)) => {
                let b = ys.partition_point(|&y| y < j) - 1;
                let pts: Vec<(f64, f64)> = stencil(b, ys.len())
                    .map(|q| (ys[q] as f64, self.values[self.at(i, ys[q])]))
                    .collect();
                lagrange(&pts, j as f64)
            }
            // a centre: along the rows, then across them
            (Err(_), Err(_)) => {
                let b = ys.partition_point(|&y| y < j) - 1;
                let pts: Vec<(f64, f64)> = stencil(b, ys.len())
                    .map(|q| (ys[q] as f64, along_row(ys[q], i)))
                    .collect();
                lagrange(&pts, j as f64)
            }
            (Ok(_), Ok(_)) => self.values[self.at(i, j)],
        }
    }

    /// After a level's requests have all arrived: predicts the points of
    /// the inactive cells, decides the next level's active cells from the
    /// surpluses, and requests the next level — repeating while a level
    /// needs no computation, until the map is done or pixels are pending.
    fn advance_levels(&mut self) {
        while self.level + 1 < self.strides.len() && self.arrived == self.order.len() {
            let (xs, ys) = self.lattices(self.level);
            let ncols = xs.len().max(2) - 1;
            let nrows = ys.len().max(2) - 1;
            let (nxs, nys) = self.lattices(self.level + 1);
            let ncols_next = nxs.len().max(2) - 1;
            let nrows_next = nys.len().max(2) - 1;
            let mut next_active = vec![false; ncols_next * nrows_next];
            let mut predicted: Vec<(usize, f64)> = Vec::new();
            for b in 0..nrows {
                for a in 0..ncols {
                    let pts = self.new_points(&xs, &ys, a, b);
                    let mut surplus = 0.0f64;
                    for &(i, j) in &pts {
                        let at = self.at(i, j);
                        let guess = self.predict(&xs, &ys, i, j);
                        match self.state[at] {
                            Px::Computed => {
                                let v = self.values[at];
                                let d = if v.is_finite() && guess.is_finite() {
                                    (v - guess).abs()
                                } else if v.is_nan() && guess.is_nan() {
                                    0.0
                                } else {
                                    f64::INFINITY
                                };
                                surplus = surplus.max(d);
                            }
                            Px::Unknown => {
                                predicted.push((at, if self.valid[at] { guess } else { f64::NAN }))
                            }
                            Px::Requested | Px::Predicted => {}
                        }
                    }
                    let (x0, x1) = (xs[a], xs[(a + 1).min(xs.len() - 1)]);
                    let (y0, y1) = (ys[b], ys[(b + 1).min(ys.len() - 1)]);
                    // invalid pixels are never predicted across
                    let touches_invalid = self.active[b * ncols + a]
                        && (y0..=y1).any(|j| (x0..=x1).any(|i| !self.valid[self.at(i, j)]));
                    let crosses_class = self.active[b * ncols + a]
                        && self.strides[self.level] >= CLASS_STRIDE
                        && self.classes.as_ref().is_some_and(|cls| {
                            let first = cls[self.at(x0, y0)];
                            (y0..=y1).any(|j| (x0..=x1).any(|i| cls[self.at(i, j)] != first))
                        });
                    // an edge cell narrower than the new stride has no new
                    // points to test yet: it stays active until it has
                    let untested = pts.is_empty() && (x1 > x0 + 1 || y1 > y0 + 1);
                    let mut refine = self.active[b * ncols + a]
                        && (surplus > SURPLUS_TOL || touches_invalid || crosses_class || untested);
                    // a fine cell beside a kink (its cubic stencil reaches
                    // across it) but linear inside: filled from its 3×3
                    // points, not refined
                    if refine
                        && !touches_invalid
                        && !crosses_class
                        && !untested
                        && self.strides[self.level] <= LINEAR_STRIDE
                        && self.linear_fill(&pts, (x0, x1), (y0, y1))
                    {
                        refine = false;
                    }
                    if refine {
                        // the children: cells of the next lattice inside this one
                        for (bb, w) in nys.windows(2).enumerate() {
                            if w[0] < y0 || w[1] > y1 {
                                continue;
                            }
                            for (aa, v) in nxs.windows(2).enumerate() {
                                if v[0] >= x0 && v[1] <= x1 {
                                    next_active[bb * ncols_next + aa] = true;
                                }
                            }
                        }
                    }
                }
            }
            for (at, v) in predicted {
                if self.state[at] == Px::Unknown {
                    self.state[at] = Px::Predicted;
                    self.values[at] = v;
                    self.resolved += 1;
                }
            }
            self.level += 1;
            self.active = next_active;
            self.request_level();
            self.paint_provisional();
        }
    }

    /// For an active cell `[x0, x1] × [y0, y1]` whose new points `pts` (edge
    /// midpoints, centre) are computed: when each is within
    /// [`SURPLUS_TOL`] of the (bi)linear interpolation of the cell's corners
    /// at its position, fills the cell's pixels not final yet by bilinear
    /// interpolation on the 3×3 points and returns `true`.
    ///
    /// Along a kink of an index (max K⁻¹ switching between two maxima of
    /// the joint torus; the area ratio at a class boundary) the cubic
    /// prediction of the cells beside it, whose 4-point stencils reach
    /// across, errs although the index is smooth inside them: without this
    /// test they were all computed to the pixel, a band some 16 pixels
    /// wide. Only at the fine strides ([`LINEAR_STRIDE`]), where the linear
    /// error of a smooth index is below the tolerance and odd (cubic) terms
    /// cannot hide from the midpoint test.
    fn linear_fill(
        &mut self,
        pts: &[(usize, usize)],
        x: (usize, usize),
        y: (usize, usize),
    ) -> bool {
        let (x0, x1) = x;
        let (y0, y1) = y;
        if pts.len() != 5 {
            return false;
        }
        let v = |p: &Self, i: usize, j: usize| p.values[p.at(i, j)];
        let corners = [
            v(self, x0, y0),
            v(self, x1, y0),
            v(self, x0, y1),
            v(self, x1, y1),
        ];
        if corners.iter().any(|c| !c.is_finite()) {
            return false;
        }
        let (xm, ym) = (pts[4].0, pts[4].1);
        // at the map's last column or row the new points need not be the
        // cell's midpoints: weigh the corners by their true position
        let u = (xm - x0) as f64 / (x1 - x0).max(1) as f64;
        let t = (ym - y0) as f64 / (y1 - y0).max(1) as f64;
        let lerp = |a: f64, b: f64, f: f64| a + (b - a) * f;
        for &(i, j) in pts {
            if self.state[self.at(i, j)] != Px::Computed {
                return false;
            }
            let lin = match (i == xm, j == ym) {
                (true, true) => lerp(
                    lerp(corners[0], corners[1], u),
                    lerp(corners[2], corners[3], u),
                    t,
                ),
                (true, false) if j == y0 => lerp(corners[0], corners[1], u),
                (true, false) => lerp(corners[2], corners[3], u),
                (false, _) if i == x0 => lerp(corners[0], corners[2], t),
                (false, _) => lerp(corners[1], corners[3], t),
            };
            let got = v(self, i, j);
            if !got.is_finite() || (got - lin).abs() > SURPLUS_TOL {
                return false;
            }
        }
        // bilinear on the 3×3 points
        let xs = [x0, xm, x1];
        let ys = [y0, ym, y1];
        let grid: Vec<f64> = ys
            .iter()
            .flat_map(|&j| xs.iter().map(move |&i| (i, j)))
            .map(|(i, j)| v(self, i, j))
            .collect();
        for j in y0..=y1 {
            let (b, t) = if j <= ym {
                (0, (j - y0) as f64 / (ym - y0).max(1) as f64)
            } else {
                (1, (j - ym) as f64 / (y1 - ym).max(1) as f64)
            };
            for i in x0..=x1 {
                let at = self.at(i, j);
                if self.state[at] != Px::Unknown {
                    continue;
                }
                let (a, u) = if i <= xm {
                    (0, (i - x0) as f64 / (xm - x0).max(1) as f64)
                } else {
                    (1, (i - xm) as f64 / (x1 - xm).max(1) as f64)
                };
                let g = |r: usize, c: usize| grid[(b + r) * 3 + a + c];
                self.values[at] = (1.0 - t) * ((1.0 - u) * g(0, 0) + u * g(0, 1))
                    + t * ((1.0 - u) * g(1, 0) + u * g(1, 1));
                self.state[at] = Px::Predicted;
                self.resolved += 1;
            }
        }
        true
    }

    /// Fills the pixels not final yet by bilinear interpolation of the
    /// current lattice (the picture until the finer levels arrive).
    fn paint_provisional(&mut self) {
        if self.is_done() {
            return;
        }
        let (xs, ys) = self.lattices(self.level);
        let (w, h) = (self.grid.w, self.grid.h);
        for j in 0..h {
            let b = ys
                .partition_point(|&y| y <= j)
                .saturating_sub(1)
                .min(ys.len() - 1);
            let (y0, y1) = (ys[b], ys[(b + 1).min(ys.len() - 1)]);
            for i in 0..w {
                let at = j * w + i;
                if matches!(self.state[at], Px::Computed | Px::Predicted) {
                    continue;
                }
                let a = xs
                    .partition_point(|&x| x <= i)
                    .saturating_sub(1)
                    .min(xs.len() - 1);
                let (x0, x1) = (xs[a], xs[(a + 1).min(xs.len() - 1)]);
                let u = if x1 > x0 {
                    (i - x0) as f64 / (x1 - x0) as f64
                } else {
                    0.0
                };
                let v = if y1 > y0 {
                    (j - y0) as f64 / (y1 - y0) as f64
                } else {
                    0.0
                };
                let val = |x: usize, y: usize| self.values[y * w + x];
                self.values[at] = (1.0 - v) * ((1.0 - u) * val(x0, y0) + u * val(x1, y0))
                    + v * ((1.0 - u) * val(x0, y1) + u * val(x1, y1));
            }
        }
    }

    /// Computes every pending pixel in order on this thread (tests, small
    /// maps).
    pub fn run(&mut self) {
        while !self.is_done() && self.arrived < self.order.len() {
            let k = self.arrived;
            let (v, found) = self.evaluate(k);
            if self.set_with_peaks(k, v, found).is_err() {
                return;
            }
        }
    }
}

#[cfg(feature = "parallel")]
impl Progressive {
    /// Computes the whole map on all cores (rayon), level by level, calling
    /// `progress(resolved, total)` after each chunk and stopping early
    /// (returning `false`) when `cancel` becomes true.
    pub fn run_parallel(
        &mut self,
        cancel: &std::sync::atomic::AtomicBool,
        mut progress: impl FnMut(usize, usize),
    ) -> bool {
        use rayon::prelude::*;
        let total = self.state.len();
        while !self.is_done() && self.arrived < self.order.len() {
            if cancel.load(std::sync::atomic::Ordering::Relaxed) {
                return false;
            }
            let start = self.arrived;
            let end = self.available().min(start + 1024);
            let this = &*self;
            let vals: Vec<(f64, Vec<[f64; 2]>)> = (start..end)
                .into_par_iter()
                .map(|k| this.evaluate(k))
                .collect();
            for (k, (v, found)) in (start..end).zip(vals) {
                if self.set_with_peaks(k, v, found).is_err() {
                    return false;
                }
            }
            progress(self.resolved, total);
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn direct(grid: &Grid, index: MapIndex, r2: f64) -> Vec<f64> {
        (0..grid.w * grid.h)
            .map(|k| {
                let (d3, d4) = grid.at(k % grid.w, k / grid.w);
                index.value(d3, d4, r2)
            })
            .collect()
    }

    #[test]
    fn lagrange_is_exact_on_cubics_and_skips_nan() {
        let f = |x: f64| 2.0 - x + 0.5 * x * x - 0.25 * x * x * x;
        let pts: Vec<(f64, f64)> = [0.0, 2.0, 4.0, 7.0].iter().map(|&x| (x, f(x))).collect();
        assert!((lagrange(&pts, 3.0) - f(3.0)).abs() < 1e-12);
        let with_nan = [(0.0, 1.0), (1.0, f64::NAN), (2.0, 3.0)];
        assert!((lagrange(&with_nan, 1.0) - 2.0).abs() < 1e-12);
        assert!(lagrange(&[(0.0, 1.0), (1.0, f64::NAN)], 0.5).is_nan());
        assert_eq!(lattice(37, 16), vec![0, 16, 32, 36]);
        assert_eq!(lattice(1, 16), vec![0]);
    }

    /// The adaptive map against the direct map of every pixel: within the
    /// maps' tolerance everywhere, with fewer evaluations.
    #[test]
    fn adaptive_maps_match_direct_maps() {
        for (index, r2, w, h, window) in [
            (MapIndex::KinvMean, 1.0, 100, 81, (0.05, 5.0)),
            (MapIndex::KinvMax, 0.5, 64, 52, (0.05, 5.0)),
            (MapIndex::Prop4, 1.0, 48, 40, (0.05, 5.0)),
            (MapIndex::KinvMean, 0.0, 48, 40, (0.05, 5.0)),
            (MapIndex::KinvMax, 1.0, 50, 40, (1.0, 3.0)),
            // invalid pixels (d3 or d4 below the minimum length) are NaN
            (MapIndex::KinvMean, 1.0, 33, 17, (-0.5, 2.0)),
        ] {
            let grid = Grid::new(window, window, w, h).unwrap();
            let mut p = Progressive::new(grid, index, r2).unwrap();
            p.run();
            assert!(p.is_done() && (p.progress() - 1.0).abs() < 1e-12);
            let d = direct(&grid, index, r2);
            let mut worst = 0.0f64;
            for (a, b) in p.values.iter().zip(&d) {
                assert_eq!(a.is_nan(), b.is_nan(), "{index:?}: {a} vs {b}");
                if b.is_finite() {
                    worst = worst.max((a - b).abs());
                }
            }
            eprintln!(
                "{index:?} r2={r2} {w}x{h}: {} of {} computed, worst {worst:.1e}",
                p.computed(),
                w * h
            );
            assert!(worst < 1e-3, "{index:?}: worst {worst}");
            if window.0 > 0.0 {
                assert!(p.computed() < w * h, "{index:?}: nothing saved");
            }
        }
    }

    /// A synthetic index with a straight kink (any values can be fed
    /// through `order`/`set`): the cells beside the kink are filled
    /// linearly, only a narrow band along it is computed, and the map stays
    /// within the tolerance.
    #[test]
    fn a_kink_is_computed_in_a_narrow_band_only() {
        let f = |d3: f64, d4: f64| 0.3 * (d3 - 2.5).abs() + 0.02 * d4 * d4 + 0.02 * d3;
        let grid = Grid::new((0.05, 5.0), (0.05, 5.0), 200, 120).unwrap();
        let mut p = Progressive::new(grid, MapIndex::KinvMax, 1.0).unwrap();
        while !p.is_done() {
            let k = p.computed();
            let (i, j) = p.order()[k];
            let (d3, d4) = grid.at(i as usize, j as usize);
            p.set(k, f(d3, d4)).unwrap();
        }
        let mut worst = 0.0f64;
        for k in 0..200 * 120 {
            let (d3, d4) = grid.at(k % 200, k / 200);
            worst = worst.max((p.values[k] - f(d3, d4)).abs());
        }
        assert!(worst < 1e-3, "worst {worst}");
        // the coarse levels (stride 16 and 8: ~ 400 pixels) and a band a few
        // pixels wide along the 120 rows of the kink
        assert!(p.computed() < 1700, "{} computed", p.computed());
    }

    /// Max K⁻¹ from the neighbours' maxima (the fine levels) is as faithful
    /// as the full 48-grid search it replaces: against an independent finer
    /// search (96×96 grid, compass to 1e-7) of every such pixel, its worst
    /// shortfall is no larger and it falls short by more than 3e-4 no more
    /// often. (On four 200×162 maps, 41,500 such pixels: the full search is
    /// short by up to 1.8e-3, on 15 pixels by more than 3e-4 — narrow or
    /// nearly level maxima beside a symmetry line; the hinted one by 8e-4 on
    /// one pixel.)
    #[test]
    fn max_kinv_from_the_neighbours_maxima_is_as_faithful_as_the_full_search() {
        for r2 in [0.0, 0.5, 2.0] {
            let grid = Grid::new((0.05, 5.0), (0.05, 5.0), 120, 96).unwrap();
            let mut p = Progressive::new(grid, MapIndex::KinvMax, r2).unwrap();
            let mut hinted = 0;
            let (mut worst_h, mut worst_f, mut over_h, mut over_f) = (0.0f64, 0.0f64, 0, 0);
            while !p.is_done() {
                let k = p.computed();
                let from_hints = !p.hints(k).is_empty();
                let (v, found) = p.evaluate(k);
                if from_hints {
                    hinted += 1;
                    let (i, j) = p.order()[k];
                    let (d3, d4) = grid.at(i as usize, j as usize);
                    let m = crate::params::Manipulator::new(d3, d4, r2).unwrap();
                    let reference = crate::indices::kinv_max(&m, 96).0;
                    let full = crate::indices::kinv_max_map(&m);
                    worst_h = worst_h.max(reference - v);
                    worst_f = worst_f.max(reference - full);
                    over_h += usize::from(reference - v > 3e-4);
                    over_f += usize::from(reference - full > 3e-4);
                }
                p.set_with_peaks(k, v, found).unwrap();
            }
            assert!(hinted > 1000, "r2 = {r2}: {hinted} pixels from hints");
            assert!(
                worst_h <= worst_f + 1e-4 && over_h <= over_f,
                "r2 = {r2}: hinted short by {worst_h} ({over_h} > 3e-4), full by {worst_f} ({over_f})"
            );
        }
    }

    /// The area-ratio map at a realistic size: every predicted pixel within
    /// the maps' tolerance of its direct value (class boundaries refined
    /// from the coarsest level only, the surplus doing the rest).
    #[test]
    fn the_area_ratio_map_is_within_the_tolerance_where_predicted() {
        let grid = Grid::new((0.05, 5.0), (0.05, 5.0), 120, 96).unwrap();
        let mut p = Progressive::new(grid, MapIndex::Prop4, 1.0).unwrap();
        p.run();
        let mut worst = 0.0f64;
        let mut predicted = 0;
        for k in 0..120 * 96 {
            if p.state[k] == Px::Predicted {
                predicted += 1;
                let (d3, d4) = grid.at(k % 120, k / 120);
                worst = worst.max((MapIndex::Prop4.value(d3, d4, 1.0) - p.values[k]).abs());
            }
        }
        assert!(predicted > 5000, "{predicted} predicted");
        assert!(worst < 1e-3, "worst {worst}");
    }

    #[test]
    fn levels_grow_the_order_and_refuse_bad_values() {
        let grid = Grid::new((1.0, 4.0), (0.5, 3.0), 37, 23).unwrap();
        let mut p = Progressive::new(grid, MapIndex::KinvMax, 1.0).unwrap();
        let first = p.coarse_len();
        assert!(first < p.available() && p.available() < 37 * 23);
        assert!(p.set(p.available(), 0.5).is_err());
        let mut levels = 0;
        let mut seen_first = false;
        while !p.is_done() {
            let k = p.computed();
            let (i, j) = p.order()[k];
            let (d3, d4) = grid.at(i as usize, j as usize);
            if p.set(k, MapIndex::KinvMax.value(d3, d4, 1.0)).unwrap() {
                levels += 1;
                seen_first = true;
                // after a level the picture is complete
                assert!(p.values.iter().all(|v| v.is_finite()));
            }
        }
        assert!(seen_first && levels >= 1);
        assert!(p.set(0, 0.1).is_err(), "a pixel set twice");
        let mut seen = vec![0u8; 37 * 23];
        for &(i, j) in p.order() {
            seen[j as usize * 37 + i as usize] += 1;
        }
        assert!(seen.iter().all(|&s| s <= 1));
    }

    #[test]
    fn tiny_maps_are_complete() {
        for (w, h) in [(1, 1), (1, 5), (3, 2), (17, 1)] {
            let grid = Grid::new((1.0, 2.0), (1.0, 2.0), w, h).unwrap();
            let mut p = Progressive::new(grid, MapIndex::KinvMean, 1.0).unwrap();
            p.run();
            assert!(p.is_done(), "{w}x{h}");
            assert!(p.values.iter().all(|v| v.is_finite()), "{w}x{h}");
        }
    }

    #[cfg(feature = "parallel")]
    #[test]
    fn parallel_run_equals_sequential_and_can_cancel() {
        use std::sync::atomic::AtomicBool;
        let g = Grid::new((1.0, 4.0), (0.5, 3.0), 30, 20).unwrap();
        let mut a = Progressive::new(g, MapIndex::KinvMean, 1.0).unwrap();
        let mut b = a.clone();
        a.run();
        let mut calls = 0;
        assert!(b.run_parallel(&AtomicBool::new(false), |_, _| calls += 1));
        assert_eq!(a.values, b.values);
        assert!(calls >= 1);
        let mut c = Progressive::new(g, MapIndex::KinvMean, 1.0).unwrap();
        assert!(!c.run_parallel(&AtomicBool::new(true), |_, _| {}));
        assert!(!c.is_done());
    }
}
