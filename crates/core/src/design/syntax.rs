//! A design [`Query`] as text: one syntax for every front end (command-line
//! flag values, form fields, URL parameters).
//!
//! | part | text | example |
//! |---|---|---|
//! | objectives | comma-separated names | `kinv_mean,prop4` |
//! | topologies | comma-separated `WT1` … `WT9` | `WT3,WT4` |
//! | cuspidal | `yes`, `no` (or empty: either) | `yes` |
//! | bound | `NAME=VALUE` | `prop4=0.1` |
//! | task disc | `RHO,Z,RADIUS[,four]` | `2,0.2,0.1,four` |
//! | range | `A:B` (`A:A` fixes the axis) | `1:1` |
//!
//! In the URL hash a query is the keys `dmax`, `dmin`, `dwt`, `dcusp`,
//! `dnocav`, `dnovoid`, `dlo` and `dhi` (bounds, `;`-separated),
//! `dtask`, `dd3`, `dd4`, `dr2` and `dtol`, next to the manipulator's
//! `d3`, `d4`, `r2` ([`to_hash`], [`from_hash`]).

use crate::classify::Topology;
use crate::design::{Bound, Goal, Objective, Query, Sense, TaskDisc, DEFAULT_BOX};
use crate::error::{Error, Result};

fn bad(m: String) -> Error {
    Error::InvalidQuery(m)
}

/// A number as a person types it (a decimal comma is a point when there is
/// no point).
fn number(what: &str, v: &str) -> Result<f64> {
    let t = v.trim();
    let t = if t.contains(',') && !t.contains('.') {
        t.replace(',', ".")
    } else {
        t.to_string()
    };
    t.parse::<f64>()
        .map_err(|_| bad(format!("{what}: '{}' is not a number", v.trim())))
}

/// Comma-separated objective names.
pub fn parse_objectives(list: &str) -> Result<Vec<Objective>> {
    list.split(',')
        .filter(|s| !s.trim().is_empty())
        .map(Objective::from_name)
        .collect()
}

/// Comma-separated topology names (`WT3`, case-insensitive).
pub fn parse_topologies(list: &str) -> Result<Vec<Topology>> {
    list.split(',')
        .filter(|s| !s.trim().is_empty())
        .map(|s| {
            let s = s.trim().to_ascii_uppercase();
            Topology::from_label(&s)
                .ok_or_else(|| bad(format!("unknown topology '{s}' (WT1 … WT9)")))
        })
        .collect()
}

/// `yes`, `no`, or empty (either).
pub fn parse_cuspidal(s: &str) -> Result<Option<bool>> {
    match s.trim() {
        "" | "either" => Ok(None),
        "yes" => Ok(Some(true)),
        "no" => Ok(Some(false)),
        o => Err(bad(format!("cuspidal '{o}': expected yes or no"))),
    }
}

/// `NAME=VALUE`, a lower (`at_least`) or upper bound.
pub fn parse_bound(s: &str, at_least: bool) -> Result<Bound> {
    let (n, v) = s
        .split_once('=')
        .ok_or_else(|| bad(format!("bound '{s}': expected NAME=VALUE")))?;
    Ok(Bound {
        objective: Objective::from_name(n)?,
        at_least,
        limit: number(&format!("bound '{s}'"), v)?,
    })
}

/// `RHO,Z,RADIUS` or `RHO,Z,RADIUS,four`.
pub fn parse_task(s: &str) -> Result<TaskDisc> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let four = match parts.len() {
        3 => false,
        4 if parts[3] == "four" => true,
        _ => {
            return Err(bad(format!(
                "task '{s}': expected RHO,Z,RADIUS or RHO,Z,RADIUS,four"
            )))
        }
    };
    let what = format!("task '{s}'");
    Ok(TaskDisc {
        rho: number(&what, parts[0])?,
        z: number(&what, parts[1])?,
        radius: number(&what, parts[2])?,
        four,
    })
}

/// `A:B` for the axis `name`.
pub fn parse_range(name: &str, s: &str) -> Result<(f64, f64)> {
    let (a, b) = s
        .split_once(':')
        .ok_or_else(|| bad(format!("{name} range '{s}': expected A:B")))?;
    let what = format!("{name} range '{s}'");
    Ok((number(&what, a)?, number(&what, b)?))
}

/// The parts of a query as text, each optional (empty = the default).
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct QueryText {
    /// Objectives to maximise.
    pub maximize: String,
    /// Objectives to minimise.
    pub minimize: String,
    /// Allowed topologies.
    pub wt: String,
    /// `yes`, `no` or empty.
    pub cuspidal: String,
    /// No toroidal cavity.
    pub no_cavity: bool,
    /// No axial void.
    pub no_axial_void: bool,
    /// Lower bounds `NAME=VALUE`.
    pub min: Vec<String>,
    /// Upper bounds `NAME=VALUE`.
    pub max: Vec<String>,
    /// Task disc.
    pub task: String,
    /// Ranges `A:B`.
    pub d3: String,
    /// d4 range.
    pub d4: String,
    /// r2 range.
    pub r2: String,
    /// Objective tolerance.
    pub tolerance: String,
}

impl QueryText {
    /// The validated query (without objectives: maximise `kinv_mean` and
    /// `prop4`).
    pub fn query(&self) -> Result<Query> {
        let mut goals = Vec::new();
        for (list, sense) in [
            (&self.maximize, Sense::Maximize),
            (&self.minimize, Sense::Minimize),
        ] {
            goals.extend(
                parse_objectives(list)?
                    .into_iter()
                    .map(|objective| Goal { objective, sense }),
            );
        }
        if self.maximize.trim().is_empty() && self.minimize.trim().is_empty() {
            goals = [Objective::KinvMean, Objective::Prop4]
                .map(|objective| Goal {
                    objective,
                    sense: Sense::Maximize,
                })
                .to_vec();
        }
        let mut q = Query::new(goals);
        if !self.wt.trim().is_empty() {
            q.wt = Some(parse_topologies(&self.wt)?);
        }
        q.cuspidal = parse_cuspidal(&self.cuspidal)?;
        q.no_cavity = self.no_cavity;
        q.no_axial_void = self.no_axial_void;
        for (list, at_least) in [(&self.min, true), (&self.max, false)] {
            for b in list.iter().filter(|b| !b.trim().is_empty()) {
                q.bounds.push(parse_bound(b, at_least)?);
            }
        }
        if !self.task.trim().is_empty() {
            q.task = Some(parse_task(&self.task)?);
        }
        for (k, (name, s)) in [("d3", &self.d3), ("d4", &self.d4), ("r2", &self.r2)]
            .into_iter()
            .enumerate()
        {
            q.boxes[k] = if s.trim().is_empty() {
                DEFAULT_BOX[k]
            } else {
                parse_range(name, s)?
            };
        }
        if !self.tolerance.trim().is_empty() {
            q.tolerance = number("tolerance", &self.tolerance)?;
        }
        q.validate()?;
        Ok(q)
    }

    /// The text of a query (each part in the syntax above; defaults empty).
    pub fn of(q: &Query) -> QueryText {
        let names = |s: Sense| {
            q.goals
                .iter()
                .filter(|g| g.sense == s)
                .map(|g| g.objective.name())
                .collect::<Vec<_>>()
                .join(",")
        };
        let bounds = |at_least: bool| {
            q.bounds
                .iter()
                .filter(|b| b.at_least == at_least)
                .map(|b| format!("{}={}", b.objective.name(), b.limit))
                .collect()
        };
        let range = |k: usize| {
            if q.boxes[k] == DEFAULT_BOX[k] {
                String::new()
            } else {
                format!("{}:{}", q.boxes[k].0, q.boxes[k].1)
            }
        };
        QueryText {
            maximize: names(Sense::Maximize),
            minimize: names(Sense::Minimize),
            wt: q
                .wt
                .as_ref()
                .map(|w| w.iter().map(|t| t.label()).collect::<Vec<_>>().join(","))
                .unwrap_or_default(),
            cuspidal: match q.cuspidal {
                None => String::new(),
                Some(true) => "yes".into(),
                Some(false) => "no".into(),
            },
            no_cavity: q.no_cavity,
            no_axial_void: q.no_axial_void,
            min: bounds(true),
            max: bounds(false),
            task: q
                .task
                .map(|t| {
                    format!(
                        "{},{},{}{}",
                        t.rho,
                        t.z,
                        t.radius,
                        if t.four { ",four" } else { "" }
                    )
                })
                .unwrap_or_default(),
            d3: range(0),
            d4: range(1),
            r2: range(2),
            tolerance: if q.tolerance == crate::design::DEFAULT_TOLERANCE {
                String::new()
            } else {
                format!("{}", q.tolerance)
            },
        }
    }
}

/// The hash keys of a query (`dmax=…&dmin=…&…`), defaults left out;
/// `dmax` is always present (it marks a design study in the hash).
pub fn to_hash(q: &Query) -> String {
    let t = QueryText::of(q);
    let mut parts = vec![format!("dmax={}", t.maximize)];
    let mut add = |k: &str, v: &str| {
        if !v.is_empty() {
            parts.push(format!("{k}={v}"));
        }
    };
    add("dmin", &t.minimize);
    add("dwt", &t.wt);
    add("dcusp", &t.cuspidal);
    add("dnocav", if t.no_cavity { "1" } else { "" });
    add("dnovoid", if t.no_axial_void { "1" } else { "" });
    add("dlo", &t.min.join(";"));
    add("dhi", &t.max.join(";"));
    add("dtask", &t.task);
    add("dd3", &t.d3);
    add("dd4", &t.d4);
    add("dr2", &t.r2);
    add("dtol", &t.tolerance);
    parts.join("&")
}

/// The query of a hash, `None` when it has no design study (no `dmax`).
pub fn from_hash(hash: &str) -> Option<Result<Query>> {
    let body = hash.trim_start_matches('#');
    let mut t = QueryText::default();
    let mut found = false;
    for part in body.split('&').filter(|p| !p.is_empty()) {
        let (k, v) = part.split_once('=').unwrap_or((part, ""));
        let v = v.to_string();
        match k {
            "dmax" => {
                found = true;
                t.maximize = v;
            }
            "dmin" => t.minimize = v,
            "dwt" => t.wt = v,
            "dcusp" => t.cuspidal = v,
            "dnocav" => t.no_cavity = v == "1",
            "dnovoid" => t.no_axial_void = v == "1",
            "dlo" => t.min = v.split(';').map(str::to_string).collect(),
            "dhi" => t.max = v.split(';').map(str::to_string).collect(),
            "dtask" => t.task = v,
            "dd3" => t.d3 = v,
            "dd4" => t.d4 = v,
            "dr2" => t.r2 = v,
            "dtol" => t.tolerance = v,
            _ => {}
        }
    }
    found.then(|| t.query())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn text_and_hash_round_trip() {
        let t = QueryText {
            maximize: "kinv_mean".into(),
            minimize: "length".into(),
            wt: "wt3,WT4".into(),
            cuspidal: "yes".into(),
            no_cavity: true,
            no_axial_void: false,
            min: vec!["prop4=0,1".into()],
            max: vec![],
            task: "2,0.2,0.1,four".into(),
            d3: "0.5:4".into(),
            d4: String::new(),
            r2: "1:1".into(),
            tolerance: String::new(),
        };
        let q = t.query().unwrap();
        assert_eq!(q.bounds[0].limit, 0.1, "a decimal comma");
        assert_eq!(q.boxes[2], (1.0, 1.0));
        let h = to_hash(&q);
        assert_eq!(
            h,
            "dmax=kinv_mean&dmin=length&dwt=WT3,WT4&dcusp=yes&dnocav=1&dlo=prop4=0.1\
             &dtask=2,0.2,0.1,four&dd3=0.5:4&dr2=1:1"
        );
        let back = from_hash(&format!("#d3=2&d4=1.5&r2=1&{h}"))
            .unwrap()
            .unwrap();
        assert_eq!(back, q);
        assert!(from_hash("#d3=2&d4=1.5&r2=1").is_none());
        // the default query: dmax empty
        let d = QueryText::default().query().unwrap();
        assert_eq!(d.goals.len(), 2);
        assert_eq!(from_hash(&format!("#{}", to_hash(&d))).unwrap().unwrap(), d);
    }

    #[test]
    fn bad_text_names_the_part() {
        let t = |f: fn(&mut QueryText)| {
            let mut q = QueryText::default();
            f(&mut q);
            q.query().unwrap_err().to_string()
        };
        assert!(t(|q| q.maximize = "speed".into()).contains("unknown objective 'speed'"));
        assert!(t(|q| q.wt = "WT0".into()).contains("unknown topology 'WT0'"));
        assert!(t(|q| q.cuspidal = "maybe".into()).contains("expected yes or no"));
        assert!(t(|q| q.min = vec!["prop4".into()]).contains("expected NAME=VALUE"));
        assert!(t(|q| q.task = "1,2".into()).contains("expected RHO,Z,RADIUS"));
        assert!(t(|q| q.d3 = "3:x".into()).contains("'x' is not a number"));
        assert!(t(|q| q.d3 = "3:1".into()).contains("d3 range"));
    }
}
