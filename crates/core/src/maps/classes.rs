//! Class maps over any two of a robot's parameters: each cell of an
//! `nx × ny` grid is a robot, classified by its singular set (cusps, nodes,
//! the most solutions a point has, a toroidal cavity) and, when it is one
//! of the orthogonal family, by its workspace topology WT1–WT9; the
//! boundaries where the class changes are traced between the cells.
//!
//! **Units.** Lengths in units of d2; the twists α2, α3 in **degrees** on
//! the axes and in the robot's parameters here (as the user reads them),
//! turned into radians when the robot is built ([`Robot::from_degrees`]).
//!
//! **Boundaries** (dual marching squares on a class field): two side by
//! side cells of different classes put a boundary point halfway between
//! their centres. Each square of four neighbouring centres joins its
//! boundary points: two by a segment, three or four (a junction of classes)
//! each to the square's middle. The segments are joined into polylines. A
//! boundary point is within half a cell of a change of class along the
//! line of two centres — as near as the grid can say.

use crate::classify::{classify, Topology};
use crate::error::{Error, Result};
use crate::general::section_class;
use crate::robot::Robot;
use serde::{Deserialize, Serialize};

/// A robot parameter a map can run along.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Param {
    /// d3 (units of d2).
    D3,
    /// d4.
    D4,
    /// r2.
    R2,
    /// r3.
    R3,
    /// α2, degrees.
    Alpha2,
    /// α3, degrees.
    Alpha3,
}

impl Param {
    /// All six, in the order of the command line's list.
    pub const ALL: [Param; 6] = [
        Param::D3,
        Param::D4,
        Param::R2,
        Param::R3,
        Param::Alpha2,
        Param::Alpha3,
    ];

    /// `d3`, `d4`, `r2`, `r3`, `alpha2`, `alpha3` (its name in every front end).
    pub fn name(self) -> &'static str {
        match self {
            Param::D3 => "d3",
            Param::D4 => "d4",
            Param::R2 => "r2",
            Param::R3 => "r3",
            Param::Alpha2 => "alpha2",
            Param::Alpha3 => "alpha3",
        }
    }

    /// The parameter of a name ([`Param::name`]; `a2`, `a3` too).
    pub fn from_name(s: &str) -> Result<Param> {
        match s.trim() {
            "a2" => Ok(Param::Alpha2),
            "a3" => Ok(Param::Alpha3),
            t => Param::ALL
                .into_iter()
                .find(|p| p.name() == t)
                .ok_or_else(|| {
                    Error::InvalidMap(format!(
                        "unknown map parameter \"{}\": one of d3, d4, r2, r3, alpha2, alpha3",
                        t.chars().take(40).collect::<String>()
                    ))
                }),
        }
    }

    /// Its symbol in a sentence: `d3`, …, `α2`, `α3`.
    pub fn symbol(self) -> &'static str {
        match self {
            Param::Alpha2 => "α2",
            Param::Alpha3 => "α3",
            p => p.name(),
        }
    }

    /// How an axis shows it: `d3 / d2`, `α2 (°)`.
    pub fn label(self) -> &'static str {
        match self {
            Param::D3 => "d3 / d2",
            Param::D4 => "d4 / d2",
            Param::R2 => "r2 / d2",
            Param::R3 => "r3 / d2",
            Param::Alpha2 => "α2 (°)",
            Param::Alpha3 => "α3 (°)",
        }
    }
}

/// A robot's six parameters as a map holds them (α in degrees).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct RobotParams {
    /// d3.
    pub d3: f64,
    /// d4.
    pub d4: f64,
    /// r2.
    pub r2: f64,
    /// r3.
    pub r3: f64,
    /// α2, degrees.
    pub alpha2: f64,
    /// α3, degrees.
    pub alpha3: f64,
}

impl RobotParams {
    /// The paper's robot (2, 1.5, 1) of the family.
    pub const DEFAULT: RobotParams = RobotParams {
        d3: 2.0,
        d4: 1.5,
        r2: 1.0,
        r3: 0.0,
        alpha2: -90.0,
        alpha3: 90.0,
    };

    /// These parameters with `p` set to `v`.
    pub fn with(mut self, p: Param, v: f64) -> RobotParams {
        match p {
            Param::D3 => self.d3 = v,
            Param::D4 => self.d4 = v,
            Param::R2 => self.r2 = v,
            Param::R3 => self.r3 = v,
            Param::Alpha2 => self.alpha2 = v,
            Param::Alpha3 => self.alpha3 = v,
        }
        self
    }

    /// The value of `p`.
    pub fn get(&self, p: Param) -> f64 {
        match p {
            Param::D3 => self.d3,
            Param::D4 => self.d4,
            Param::R2 => self.r2,
            Param::R3 => self.r3,
            Param::Alpha2 => self.alpha2,
            Param::Alpha3 => self.alpha3,
        }
    }

    /// The robot (validated).
    pub fn robot(&self) -> Result<Robot> {
        Robot::from_degrees(self.alpha2, self.alpha3, self.d3, self.d4, self.r2, self.r3)
    }
}

/// One axis of a map: a parameter from `min` to `max` in `n` cells.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Axis {
    /// The parameter.
    #[serde(rename = "name")]
    pub param: Param,
    /// Low edge.
    pub min: f64,
    /// High edge.
    pub max: f64,
    /// Cells.
    pub n: usize,
}

/// Most cells along an axis.
pub const MAX_CELLS: usize = 2000;

impl Axis {
    /// An axis; `min < max`, both finite, `1 ≤ n ≤ MAX_CELLS`.
    pub fn new(param: Param, min: f64, max: f64, n: usize) -> Result<Axis> {
        let name = param.name();
        if !(min.is_finite() && max.is_finite()) || min >= max {
            return Err(Error::InvalidMap(format!(
                "the {name} axis needs finite MIN < MAX (got {}:{})",
                crate::error::short(min),
                crate::error::short(max)
            )));
        }
        if n == 0 || n > MAX_CELLS {
            return Err(Error::InvalidMap(format!(
                "the {name} axis needs 1 to {MAX_CELLS} cells (got {n})"
            )));
        }
        Ok(Axis { param, min, max, n })
    }

    /// `NAME:MIN:MAX` (the command line's and the URL's form).
    pub fn parse(spec: &str, n: usize) -> Result<Axis> {
        let parts: Vec<&str> = spec.split(':').collect();
        let [name, lo, hi] = parts[..] else {
            return Err(Error::InvalidMap(format!(
                "a map axis is NAME:MIN:MAX (got \"{}\")",
                spec.chars().take(60).collect::<String>()
            )));
        };
        let num = |t: &str| {
            t.trim().parse::<f64>().map_err(|_| {
                Error::InvalidMap(format!("\"{t}\" in the axis \"{spec}\" is not a number"))
            })
        };
        Axis::new(Param::from_name(name)?, num(lo)?, num(hi)?, n)
    }

    /// The centre of cell `i`.
    pub fn centre(&self, i: usize) -> f64 {
        self.min + (self.max - self.min) * (i as f64 + 0.5) / self.n as f64
    }
}

/// The class of one robot of a map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct CellClass {
    /// Cusps of the section.
    pub cusps: usize,
    /// Nodes (ρ > 0).
    pub nodes: usize,
    /// The most inverse solutions a point has (2 or 4; 0 never: every
    /// robot reaches something).
    pub max_solutions: usize,
    /// A toroidal cavity.
    pub cavity: bool,
    /// Has a cusp.
    pub cuspidal: bool,
    /// The workspace topology when the robot is of the family (the closed
    /// form), else `None`.
    pub wt: Option<Topology>,
}

impl CellClass {
    /// The class of `r`: for a robot of the family, its workspace topology
    /// by the closed form and that topology's cusps, nodes, cavity and
    /// solutions (exact, as the family's map); for any other robot, the
    /// general analysis ([`section_class`]: the numbers of
    /// [`crate::general::analyse`]).
    pub fn of(r: &Robot) -> CellClass {
        if let Some(man) = r.as_family() {
            return CellClass::of_topology(classify(&man).wt);
        }
        let g = section_class(r);
        CellClass {
            cusps: g.cusps,
            nodes: g.nodes,
            max_solutions: g.max_solutions,
            cavity: g.cavity,
            cuspidal: g.cusps > 0,
            wt: None,
        }
    }

    /// The class of a workspace topology of the family.
    pub fn of_topology(t: Topology) -> CellClass {
        let (cusps, nodes) = t.cusps_nodes();
        let p = t.properties();
        CellClass {
            cusps: cusps as usize,
            nodes: nodes as usize,
            max_solutions: if p.four_solution_region { 4 } else { 2 },
            cavity: p.cavity,
            cuspidal: cusps > 0,
            wt: Some(t),
        }
    }

    /// Its words: `WT3: 4 cusps, 0 nodes, 4 solutions` (no WT outside the
    /// family; `, a cavity` when there is one).
    pub fn describe(&self) -> String {
        let wt = self
            .wt
            .map(|t| format!("{}: ", t.label()))
            .unwrap_or_default();
        let cavity = if self.cavity { ", a cavity" } else { "" };
        format!(
            "{wt}{} cusp{}, {} node{}, {} solutions{cavity}",
            self.cusps,
            if self.cusps == 1 { "" } else { "s" },
            self.nodes,
            if self.nodes == 1 { "" } else { "s" },
            self.max_solutions
        )
    }
}

/// What a map is of: two axes and the parameters not mapped.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct MapSpec {
    /// Horizontal axis.
    pub x: Axis,
    /// Vertical axis.
    pub y: Axis,
    /// The other parameters (those of the axes are overwritten per cell).
    pub fixed: RobotParams,
}

impl MapSpec {
    /// A map; the axes are two different parameters and every robot of the
    /// map (every cell centre) is valid. The domain is a product of one
    /// condition per parameter (d3, d4 > 0, r2 ≥ 0, |r3| bounded, α2 away
    /// from 0° and 180°, α3 not 0° or 180°), so the centres of each axis
    /// are checked with the other at one of its centres: an α2 axis across
    /// 0° is refused, an edge at d3 = 0 is fine.
    pub fn new(x: Axis, y: Axis, fixed: RobotParams) -> Result<MapSpec> {
        if x.param == y.param {
            return Err(Error::InvalidMap(format!(
                "the two axes are both {}: choose two different parameters",
                x.param.name()
            )));
        }
        let s = MapSpec { x, y, fixed };
        let (x0, y0) = (x.centre(0), y.centre(0));
        let along_x = (0..x.n).map(|i| (x.centre(i), y0));
        let along_y = (0..y.n).map(|j| (x0, y.centre(j)));
        for (a, b) in along_x.chain(along_y) {
            s.params_at(a, b).robot().map_err(|e| {
                Error::InvalidMap(format!(
                    "at {} = {}, {} = {}: {e}",
                    x.param.name(),
                    crate::error::short(a),
                    y.param.name(),
                    crate::error::short(b)
                ))
            })?;
        }
        Ok(s)
    }

    /// The parameters of the point `(x, y)` of the map.
    pub fn params_at(&self, x: f64, y: f64) -> RobotParams {
        self.fixed.with(self.x.param, x).with(self.y.param, y)
    }

    /// The cell centres, row by row from the bottom (`y` ascending), each
    /// row from the left.
    pub fn centres(&self) -> Vec<(f64, f64)> {
        (0..self.y.n)
            .flat_map(|j| (0..self.x.n).map(move |i| (self.x.centre(i), self.y.centre(j))))
            .collect()
    }
}

/// A computed class map.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ClassMap {
    /// What it is of.
    pub spec: MapSpec,
    /// Per cell, in the order of [`MapSpec::centres`].
    pub cells: Vec<CellClass>,
}

impl ClassMap {
    /// Classifies every cell (on all cores with the `parallel` feature).
    pub fn compute(spec: MapSpec) -> Result<ClassMap> {
        let centres = spec.centres();
        let one = |&(x, y): &(f64, f64)| spec.params_at(x, y).robot().map(|r| CellClass::of(&r));
        #[cfg(feature = "parallel")]
        let cells: Result<Vec<CellClass>> = {
            use rayon::prelude::*;
            centres.par_iter().map(one).collect()
        };
        #[cfg(not(feature = "parallel"))]
        let cells: Result<Vec<CellClass>> = centres.iter().map(one).collect();
        Ok(ClassMap {
            spec,
            cells: cells?,
        })
    }

    /// The class of cell `(i, j)` (column, row from the bottom).
    pub fn at(&self, i: usize, j: usize) -> &CellClass {
        &self.cells[j * self.spec.x.n + i]
    }

    /// The cell `(i, j)` of class `class` deepest inside its region: the
    /// farthest (in steps between side-by-side cells) from any cell of
    /// another class and from the map's edge, the first such in cell order
    /// (a robot to show for the class, away from where it changes). `None`
    /// when no cell has that class.
    pub fn representative(&self, class: &CellClass) -> Option<(usize, usize)> {
        let (nx, ny) = (self.spec.x.n, self.spec.y.n);
        let n = nx * ny;
        // breadth-first from the cells on a change or on the edge
        let mut depth = vec![usize::MAX; n];
        let mut queue = std::collections::VecDeque::new();
        for (k, d) in depth.iter_mut().enumerate() {
            let (i, j) = (k % nx, k / nx);
            let edge = i == 0 || j == 0 || i + 1 == nx || j + 1 == ny;
            let change = [(i > 0, k.wrapping_sub(1)), (i + 1 < nx, k + 1)]
                .into_iter()
                .chain([(j > 0, k.wrapping_sub(nx)), (j + 1 < ny, k + nx)])
                .any(|(inside, m)| inside && self.cells[m] != self.cells[k]);
            if edge || change {
                *d = 0;
                queue.push_back(k);
            }
        }
        while let Some(k) = queue.pop_front() {
            let (i, j) = (k % nx, k / nx);
            for (inside, m) in [
                (i > 0, k.wrapping_sub(1)),
                (i + 1 < nx, k + 1),
                (j > 0, k.wrapping_sub(nx)),
                (j + 1 < ny, k + nx),
            ] {
                if inside && depth[m] == usize::MAX {
                    depth[m] = depth[k] + 1;
                    queue.push_back(m);
                }
            }
        }
        (0..n)
            .filter(|&k| self.cells[k] == *class)
            .max_by_key(|&k| (depth[k], std::cmp::Reverse(k)))
            .map(|k| (k % nx, k / nx))
    }

    /// The distinct classes with their number of cells, most cells first.
    pub fn classes(&self) -> Vec<(CellClass, usize)> {
        let mut out: Vec<(CellClass, usize)> = Vec::new();
        for c in &self.cells {
            match out.iter_mut().find(|(d, _)| d == c) {
                Some(e) => e.1 += 1,
                None => out.push((*c, 1)),
            }
        }
        out.sort_by_key(|e| std::cmp::Reverse(e.1));
        out
    }

    /// The boundaries between classes as polylines of `[x, y]` (see the
    /// module doc); closed ones end where they start.
    pub fn boundaries(&self) -> Vec<Vec<[f64; 2]>> {
        let (nx, ny) = (self.spec.x.n, self.spec.y.n);
        let (x, y) = (self.spec.x, self.spec.y);
        // one row (or column): a boundary crosses it between two cells
        if ny == 1 || nx == 1 {
            let mut lines = Vec::new();
            for k in 0..(nx * ny).saturating_sub(1) {
                if self.cells[k] == self.cells[k + 1] {
                    continue;
                }
                lines.push(if ny == 1 {
                    let m = 0.5 * (x.centre(k) + x.centre(k + 1));
                    vec![[m, y.min], [m, y.max]]
                } else {
                    let m = 0.5 * (y.centre(k) + y.centre(k + 1));
                    vec![[x.min, m], [x.max, m]]
                });
            }
            return lines;
        }
        // boundary points: horizontal links (i, j)–(i+1, j) are ids
        // j·nx + i, vertical links (i, j)–(i, j+1) are nx·ny + j·nx + i;
        // a square's middle (i, j)..(i+1, j+1) is 2·nx·ny + j·nx + i
        let hlink = |i: usize, j: usize| j * nx + i;
        let vlink = |i: usize, j: usize| nx * ny + j * nx + i;
        let middle = |i: usize, j: usize| 2 * nx * ny + j * nx + i;
        let point = |id: usize| -> [f64; 2] {
            let (kind, k) = (id / (nx * ny), id % (nx * ny));
            let (i, j) = (k % nx, k / nx);
            match kind {
                0 => [0.5 * (x.centre(i) + x.centre(i + 1)), y.centre(j)],
                1 => [x.centre(i), 0.5 * (y.centre(j) + y.centre(j + 1))],
                _ => [
                    0.5 * (x.centre(i) + x.centre(i + 1)),
                    0.5 * (y.centre(j) + y.centre(j + 1)),
                ],
            }
        };
        let mut segs: Vec<[usize; 2]> = Vec::new();
        for j in 0..ny.saturating_sub(1) {
            for i in 0..nx.saturating_sub(1) {
                let (a, b, c, d) = (
                    self.at(i, j),
                    self.at(i + 1, j),
                    self.at(i + 1, j + 1),
                    self.at(i, j + 1),
                );
                let mut pts = Vec::with_capacity(4);
                if a != b {
                    pts.push(hlink(i, j));
                }
                if b != c {
                    pts.push(vlink(i + 1, j));
                }
                if d != c {
                    pts.push(hlink(i, j + 1));
                }
                if a != d {
                    pts.push(vlink(i, j));
                }
                match pts.len() {
                    2 => segs.push([pts[0], pts[1]]),
                    3 | 4 => segs.extend(pts.iter().map(|&p| [p, middle(i, j)])),
                    _ => {}
                }
            }
        }
        // the map's edges: a link on the border with one neighbour square
        // ends its line there (nothing to add); join segments by shared ids
        let mut at: std::collections::HashMap<usize, Vec<usize>> = Default::default();
        for (k, s) in segs.iter().enumerate() {
            at.entry(s[0]).or_default().push(k);
            at.entry(s[1]).or_default().push(k);
        }
        let mut used = vec![false; segs.len()];
        let mut lines = Vec::new();
        // start at the ends (ids with one segment) and junctions first, then
        // what is left is closed loops
        let mut starts: Vec<usize> = at
            .iter()
            .filter(|(_, v)| v.len() != 2)
            .map(|(id, _)| *id)
            .collect();
        starts.sort_unstable();
        let mut loops: Vec<usize> = at.keys().copied().collect();
        loops.sort_unstable();
        for start in starts.into_iter().chain(loops) {
            while let Some(&k) = at[&start].iter().find(|&&k| !used[k]) {
                let mut line = vec![start];
                let (mut cur, mut seg) = (start, k);
                loop {
                    used[seg] = true;
                    let s = segs[seg];
                    cur = if s[0] == cur { s[1] } else { s[0] };
                    line.push(cur);
                    let next = at[&cur].iter().find(|&&m| !used[m]);
                    match next {
                        Some(&m) if at[&cur].len() == 2 => seg = m,
                        _ => break,
                    }
                }
                lines.push(line.into_iter().map(point).collect());
            }
        }
        lines
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(x: &str, nx: usize, y: &str, ny: usize) -> MapSpec {
        MapSpec::new(
            Axis::parse(x, nx).unwrap(),
            Axis::parse(y, ny).unwrap(),
            RobotParams::DEFAULT,
        )
        .unwrap()
    }

    #[test]
    fn axes_and_specs_refuse_what_they_cannot_map() {
        assert!(Axis::parse("d3:0:5", 10).is_ok());
        assert_eq!(Axis::parse("a3:80.5:95", 3).unwrap().min, 80.5);
        assert!(
            Axis::parse("d3:0.5:1,000", 3).is_err(),
            "no decimal commas (1,000?)"
        );
        for bad in ["d3:5:0", "d3:0", "theta:0:1", "d3:x:1", "d3:0:inf"] {
            let e = Axis::parse(bad, 10).unwrap_err().to_string();
            assert!(!e.is_empty(), "{bad}");
        }
        assert!(Axis::parse("d3:0:5", 0).is_err());
        let same = MapSpec::new(
            Axis::parse("d3:1:2", 4).unwrap(),
            Axis::parse("d3:1:2", 4).unwrap(),
            RobotParams::DEFAULT,
        );
        assert!(same.unwrap_err().to_string().contains("both d3"));
        // d3 below zero is no robot
        let e = MapSpec::new(
            Axis::parse("d3:-1:2", 4).unwrap(),
            Axis::parse("d4:1:2", 4).unwrap(),
            RobotParams::DEFAULT,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("d3 = -0.625"), "{e}");
        // an α2 axis across 0° (axes 1 and 2 parallel in its middle cells)
        // is refused although its corners are valid robots
        let e = MapSpec::new(
            Axis::parse("alpha2:-30:30", 5).unwrap(),
            Axis::parse("d4:1:2", 4).unwrap(),
            RobotParams::DEFAULT,
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("alpha2 = 0"), "{e}");
        // an edge at d3 = 0 is fine: the robots are the cells' centres
        assert!(MapSpec::new(
            Axis::parse("d3:0:5", 4).unwrap(),
            Axis::parse("d4:0:5", 4).unwrap(),
            RobotParams::DEFAULT
        )
        .is_ok());
    }

    #[test]
    fn a_representative_cell_is_deep_inside_its_class() {
        // two classes split by the line i = 3 on a 10 × 7 map
        let sp = spec("d3:0:5", 10, "d4:0:5", 7);
        let c = |cusps| CellClass {
            cusps,
            nodes: 0,
            max_solutions: 4,
            cavity: false,
            cuspidal: cusps > 0,
            wt: None,
        };
        let cells = (0..70)
            .map(|k| if k % 10 < 3 { c(0) } else { c(4) })
            .collect();
        let map = ClassMap { spec: sp, cells };
        // the 4-cusp side (i ≥ 3): as far from i = 2, the right edge and the
        // top and bottom as it gets
        let (i, j) = map.representative(&c(4)).unwrap();
        assert!((5..=7).contains(&i) && j == 3, "({i}, {j})");
        let (i, j) = map.representative(&c(0)).unwrap();
        assert!(i == 1 && (1..=5).contains(&j), "({i}, {j})");
        assert!(map.representative(&c(2)).is_none());
    }

    #[test]
    fn the_familys_plane_gets_the_familys_topologies() {
        let m = ClassMap::compute(spec("d3:0.5:4.5", 8, "d4:0.5:4.5", 8)).unwrap();
        for (k, (x, y)) in m.spec.centres().into_iter().enumerate() {
            let man = crate::Manipulator::new(x, y, 1.0).unwrap();
            let wt = classify(&man).wt;
            assert_eq!(m.cells[k], CellClass::of_topology(wt), "({x}, {y})");
            // the computed geometry agrees away from the surfaces
            if crate::classify::nearest_surface(&man).distance() > 0.05 {
                let g = crate::topology::geometry(&man);
                assert_eq!(
                    (g.cusps, g.nodes),
                    (m.cells[k].cusps, m.cells[k].nodes),
                    "({x}, {y})"
                );
                assert_eq!(g.cavity, m.cells[k].cavity, "({x}, {y})");
            }
        }
        assert!(m.classes().len() >= 4, "{:?}", m.classes());
    }

    #[test]
    fn a_single_row_has_its_boundaries_across_it() {
        let m = ClassMap::compute(spec("d3:0.5:3", 6, "d4:1:2", 1)).unwrap();
        let changes = (0..5).filter(|&k| m.cells[k] != m.cells[k + 1]).count();
        assert!(changes > 0, "{:?}", m.classes());
        let lines = m.boundaries();
        assert_eq!(lines.len(), changes);
        assert!(lines
            .iter()
            .all(|l| l[0][1] == 1.0 && l[1][1] == 2.0 && l[0][0] == l[1][0]));
    }

    #[test]
    fn boundary_points_sit_between_cells_of_different_classes() {
        // α3 across 90°: the family's WT3 robot and its twisted neighbours
        let m = ClassMap::compute(spec("d3:1:3", 10, "alpha3:70:110", 10)).unwrap();
        let lines = m.boundaries();
        assert!(!lines.is_empty(), "{:?}", m.classes());
        let (x, y) = (m.spec.x, m.spec.y);
        let (dx, dy) = ((x.max - x.min) / x.n as f64, (y.max - y.min) / y.n as f64);
        let class_near = |p: [f64; 2]| {
            // the classes of the cells whose centres are within one cell
            let mut seen = Vec::new();
            for j in 0..y.n {
                for i in 0..x.n {
                    if (x.centre(i) - p[0]).abs() <= dx * 1.01
                        && (y.centre(j) - p[1]).abs() <= dy * 1.01
                    {
                        seen.push(*m.at(i, j));
                    }
                }
            }
            seen
        };
        for l in &lines {
            assert!(l.len() >= 2);
            for p in l {
                let near = class_near(*p);
                assert!(
                    near.iter().any(|c| *c != near[0]),
                    "boundary point {p:?} has one class around it"
                );
            }
        }
        // every pair of side-by-side cells of different classes has its
        // boundary point on some line
        let pts: Vec<[f64; 2]> = lines.concat();
        for j in 0..y.n {
            for i in 0..x.n - 1 {
                if m.at(i, j) != m.at(i + 1, j) {
                    let mid = [0.5 * (x.centre(i) + x.centre(i + 1)), y.centre(j)];
                    let on = pts
                        .iter()
                        .any(|p| (p[0] - mid[0]).abs() < 1e-12 && (p[1] - mid[1]).abs() < 1e-12);
                    assert!(on, "{mid:?}");
                }
            }
        }
    }
}
