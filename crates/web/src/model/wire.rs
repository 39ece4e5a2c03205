//! What travels between the page and its web workers: one JSON string each
//! way, a [`ToWorker`] job and a [`FromWorker`] answer (a single crossing of
//! the wasm boundary per message; `serde_wasm_bindgen` objects cost the main
//! thread 2–8 ms a message, one crossing per number). The worker side is
//! [`work`]; `web/worker.js` only passes the strings through.
//!
//! JSON has no `NaN`: the values that can be `NaN` (a map value outside the
//! domain, an objective not computed) travel as `null` and come back `NaN`.
//! Floats cross bit for bit (serde_json's `float_roundtrip`).

use crate::model::class_map::{self, ClassJob, ClassReply};
use crate::model::design::{self, DesignJob, DesignReply};
use crate::model::overlay::{self, Job, Reply};
use serde::{Deserialize, Serialize};

/// A job for a worker.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum ToWorker {
    /// Pixels of an iso-value map.
    Map(Job),
    /// Points of a design search.
    Design(DesignJob),
    /// Cells of a class map.
    Classes(ClassJob),
}

/// A worker's answer.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum FromWorker {
    /// To a map job.
    Map(Reply),
    /// To a design job.
    Design(DesignReply),
    /// To a class-map job.
    Classes(ClassReply),
    /// To a job the worker could not read or compute at all (which of the
    /// two it was is unknown): why.
    Failed(String),
}

impl ToWorker {
    /// The job as posted (JSON).
    pub fn to_wire(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    /// A job as received.
    pub fn from_wire(s: &str) -> Result<ToWorker, String> {
        serde_json::from_str(s).map_err(|e| format!("a worker job: {e}"))
    }
}

impl FromWorker {
    /// The answer as posted back (JSON).
    pub fn to_wire(&self) -> String {
        serde_json::to_string(self).unwrap_or_default()
    }

    /// An answer as received by the page.
    pub fn from_wire(s: &str) -> Result<FromWorker, String> {
        serde_json::from_str(s).map_err(|e| format!("a worker reply: {e}"))
    }
}

/// The worker's side: the answer to a job, both as wire strings (never an
/// error: a job that cannot be read is answered [`FromWorker::Failed`]).
pub fn work(job: &str) -> String {
    match ToWorker::from_wire(job) {
        Ok(ToWorker::Map(j)) => FromWorker::Map(overlay::answer(&j)),
        Ok(ToWorker::Design(j)) => FromWorker::Design(design::answer(&j)),
        Ok(ToWorker::Classes(j)) => FromWorker::Classes(class_map::answer(&j)),
        Err(e) => FromWorker::Failed(e),
    }
    .to_wire()
}

/// `Result<Vec<f64>, String>` with `NaN` (and infinities) as `null`.
pub(crate) mod nan_values {
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    pub fn serialize<S: Serializer>(v: &Result<Vec<f64>, String>, s: S) -> Result<S::Ok, S::Error> {
        let wire: Result<Vec<Option<f64>>, &String> = match v {
            Ok(v) => Ok(v.iter().map(|x| x.is_finite().then_some(*x)).collect()),
            Err(e) => Err(e),
        };
        wire.serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(
        d: D,
    ) -> Result<Result<Vec<f64>, String>, D::Error> {
        let wire = Result::<Vec<Option<f64>>, String>::deserialize(d)?;
        Ok(wire.map(|v| v.into_iter().map(|x| x.unwrap_or(f64::NAN)).collect()))
    }
}

/// `Result<Vec<Evaluation>, String>` with the objectives not computed
/// (`NaN`) as `null`.
pub(crate) mod nan_evaluations {
    use ortho3r_core::classify::Topology;
    use ortho3r_core::design::Evaluation;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    #[derive(Serialize, Deserialize)]
    struct Wire {
        d3: f64,
        d4: f64,
        r2: f64,
        wt: Option<Topology>,
        cuspidal: bool,
        values: [Option<f64>; 10],
        feasible: bool,
        #[serde(default, skip_serializing_if = "Option::is_none")]
        within: Option<bool>,
    }

    pub fn serialize<S: Serializer>(
        v: &Result<Vec<Evaluation>, String>,
        s: S,
    ) -> Result<S::Ok, S::Error> {
        let wire: Result<Vec<Wire>, &String> = match v {
            Ok(v) => Ok(v
                .iter()
                .map(|e| Wire {
                    d3: e.d3,
                    d4: e.d4,
                    r2: e.r2,
                    wt: e.wt,
                    cuspidal: e.cuspidal,
                    values: e.values.map(|x| x.is_finite().then_some(x)),
                    feasible: e.feasible,
                    within: e.cuspidal_within_limits,
                })
                .collect()),
            Err(e) => Err(e),
        };
        wire.serialize(s)
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(
        d: D,
    ) -> Result<Result<Vec<Evaluation>, String>, D::Error> {
        let wire = Result::<Vec<Wire>, String>::deserialize(d)?;
        Ok(wire.map(|v| {
            v.into_iter()
                .map(|w| Evaluation {
                    d3: w.d3,
                    d4: w.d4,
                    r2: w.r2,
                    wt: w.wt,
                    cuspidal: w.cuspidal,
                    values: w.values.map(|x| x.unwrap_or(f64::NAN)),
                    feasible: w.feasible,
                    cuspidal_within_limits: w.within,
                })
                .collect()
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::overlay::{answer, Overlay};
    use ortho3r_core::design::{Goal, Objective, Query, Sense};
    use ortho3r_core::maps::{Grid, MapIndex};

    /// What comes back through the wire (the worker's side included).
    fn through(job: &ToWorker) -> FromWorker {
        FromWorker::from_wire(&work(&job.to_wire())).unwrap()
    }

    #[test]
    fn map_jobs_and_replies_cross_unchanged() {
        let g = Grid::new((0.5, 4.5), (0.5, 4.5), 40, 30).unwrap();
        let mut o = Overlay::new(MapIndex::KinvMax, 1.0, g, 7, 0.0, 2).unwrap();
        // run to a level with hints, whose numbers must come back bit for bit
        let mut hinted = None;
        while hinted.is_none() {
            let out = o.dispatch(&mut [0, 0]);
            assert!(!out.is_empty(), "the map ended before a hinted job");
            for (_, job) in out {
                let r = answer(&job);
                if !job.hints.is_empty() && hinted.is_none() {
                    hinted = Some((job.clone(), r.clone()));
                }
                o.receive(job.start, r.values.as_ref().unwrap(), r.peaks, 1.0)
                    .unwrap();
            }
        }
        let (job, reply) = hinted.unwrap();
        let wire = ToWorker::Map(job.clone());
        assert_eq!(ToWorker::from_wire(&wire.to_wire()).unwrap(), wire);
        assert_eq!(through(&wire), FromWorker::Map(reply));
        // NaN (outside the domain) travels as null and comes back NaN
        let r = Reply {
            gen: 3,
            start: 5,
            values: Ok(vec![0.25, f64::NAN, f64::INFINITY]),
            peaks: Vec::new(),
        };
        let text = FromWorker::Map(r.clone()).to_wire();
        assert!(text.contains("null"), "{text}");
        let FromWorker::Map(back) = FromWorker::from_wire(&text).unwrap() else {
            panic!("not a map reply: {text}");
        };
        let v = back.values.unwrap();
        assert_eq!(v[0], 0.25);
        assert!(v[1].is_nan() && v[2].is_nan());
        let e = FromWorker::Map(Reply {
            values: Err("pixel (40, 0) outside the 40x30 map".into()),
            ..r
        });
        assert_eq!(FromWorker::from_wire(&e.to_wire()).unwrap(), e);
    }

    #[test]
    fn design_jobs_and_replies_cross_unchanged_with_objectives_not_computed() {
        let query = Query::new(vec![Goal {
            objective: Objective::KinvMean,
            sense: Sense::Maximize,
        }]);
        let job = DesignJob {
            gen: 2,
            start: 24,
            query,
            points: vec![[2.0, 1.5, 1.0], [0.7, 3.1, 0.25], [7.0, 1.0, 1.0]],
        };
        let FromWorker::Design(r) = through(&ToWorker::Design(job.clone())) else {
            panic!("not a design reply");
        };
        let direct = design::answer(&job);
        assert_eq!((r.gen, r.start), (direct.gen, direct.start));
        let (got, want) = (r.evals.unwrap(), direct.evals.unwrap());
        assert_eq!(got.len(), 3);
        for (a, b) in got.iter().zip(&want) {
            // the objectives not computed are NaN on both sides, the rest equal
            for (x, y) in a.values.iter().zip(&b.values) {
                assert!(x == y || (x.is_nan() && y.is_nan()), "{x} vs {y}");
            }
            assert_eq!((a.d3, a.wt, a.feasible), (b.d3, b.wt, b.feasible));
        }
        assert!(
            want[0].values.iter().any(|v| v.is_nan()),
            "some not computed"
        );
    }

    #[test]
    fn a_design_job_within_stops_crosses_with_its_stops_and_answers() {
        let mut query = Query::new(vec![Goal {
            objective: Objective::KinvMean,
            sense: Sense::Maximize,
        }]);
        query.cuspidal = Some(true);
        query.limits = ortho3r_core::limits::Limits::parse(",0:180,").unwrap();
        let job = DesignJob {
            gen: 1,
            start: 0,
            query,
            points: vec![[2.0, 1.5, 1.0], [0.5, 2.0, 1.0]],
        };
        let ToWorker::Design(back) =
            ToWorker::from_wire(&ToWorker::Design(job.clone()).to_wire()).unwrap()
        else {
            panic!("not a design job");
        };
        assert_eq!(back.query.limits, job.query.limits);
        let FromWorker::Design(r) = through(&ToWorker::Design(job.clone())) else {
            panic!("not a design reply");
        };
        let got = r.evals.unwrap();
        // (2, 1.5, 1) keeps a posture change within θ2 in [0°, 180°]; the
        // non-cuspidal (0.5, 2, 1) cannot
        assert_eq!(got[0].cuspidal_within_limits, Some(true));
        assert!(got[0].feasible && !got[1].feasible);
        for (a, b) in got.iter().zip(design::answer(&job).evals.unwrap()) {
            assert_eq!(
                (a.feasible, a.cuspidal_within_limits),
                (b.feasible, b.cuspidal_within_limits)
            );
        }
    }

    #[test]
    fn unreadable_jobs_and_replies_are_said_to_fail() {
        assert!(matches!(
            FromWorker::from_wire(&work("not json")).unwrap(),
            FromWorker::Failed(e) if e.starts_with("a worker job")
        ));
        assert!(matches!(
            FromWorker::from_wire(&work(r#"{"Map": {"gen": 1}}"#)).unwrap(),
            FromWorker::Failed(_)
        ));
        // what worker.js sends when the engine itself failed
        assert!(matches!(
            FromWorker::from_wire(r#"{"Failed":"RuntimeError: unreachable"}"#).unwrap(),
            FromWorker::Failed(e) if e.contains("unreachable")
        ));
        assert!(FromWorker::from_wire("{}").is_err());
    }
}
