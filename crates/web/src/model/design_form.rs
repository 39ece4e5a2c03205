//! The design form as typed, and what it asks: a [`QueryText`] or a
//! sentence saying what the form cannot mean. The form refuses what the
//! query would otherwise silently drop (no topology ticked, a bound value
//! with no index to bound) instead of running something else.

use ortho3r_core::design::syntax::QueryText;
use ortho3r_core::design::Objective;

/// Every field of the form, as the person left it.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DesignForm {
    /// The objective selects: `(name, sense)`, `name` empty for "—",
    /// `sense` `max` or `min`.
    pub goals: Vec<(String, String)>,
    /// The ticked topologies (`WT1` … `WT9`).
    pub wt: Vec<String>,
    /// `yes`, `no` or empty (either).
    pub cuspidal: String,
    /// No toroidal cavity.
    pub no_cavity: bool,
    /// No axial void.
    pub no_axial_void: bool,
    /// The index a bound is on (empty for "—").
    pub bound_on: String,
    /// The bound's `≥` value as typed.
    pub bound_min: String,
    /// The bound's `≤` value as typed.
    pub bound_max: String,
    /// The task disc `ρ,z,radius`.
    pub task: String,
    /// The task disc in the 4-solution region.
    pub task_four: bool,
    /// The box's ranges `A:B`.
    pub d3: String,
    /// d4 range.
    pub d4: String,
    /// r2 range.
    pub r2: String,
}

/// The label of an objective's name (the name itself if unknown).
fn label(name: &str) -> String {
    Objective::from_name(name)
        .map(|o| o.label().to_string())
        .unwrap_or_else(|_| name.to_string())
}

/// Whether `v` reads as a number the way the core's syntax reads it (a
/// decimal comma is a point when there is no point), finite.
fn is_number(v: &str) -> bool {
    let t = if v.contains(',') && !v.contains('.') {
        v.replace(',', ".")
    } else {
        v.to_string()
    };
    t.parse::<f64>().is_ok_and(f64::is_finite)
}

impl DesignForm {
    /// The query the form asks for, or why it asks for none.
    pub fn text(&self) -> Result<QueryText, String> {
        if self.wt.is_empty() {
            return Err("tick at least one topology: with none ticked no design qualifies".into());
        }
        let bound = |v: &str, sign: &str| -> Result<Vec<String>, String> {
            let v = v.trim();
            match (self.bound_on.is_empty(), v.is_empty()) {
                (_, true) => Ok(vec![]),
                (true, false) => Err(format!(
                    "choose what the bound {v} is on (\"bound on\" is —), or clear it"
                )),
                (false, false) if !is_number(v) => Err(format!(
                    "the {sign} value of the bound on {}, '{v}', is not a number",
                    label(&self.bound_on)
                )),
                (false, false) => Ok(vec![format!("{}={v}", self.bound_on)]),
            }
        };
        let (min, max) = (bound(&self.bound_min, "≥")?, bound(&self.bound_max, "≤")?);
        if !self.bound_on.is_empty() && min.is_empty() && max.is_empty() {
            return Err(format!(
                "type a ≥ or ≤ value for the bound on {}, or set \"bound on\" to —",
                label(&self.bound_on)
            ));
        }
        let pick = |sense: &str| {
            self.goals
                .iter()
                .filter(|(o, s)| !o.is_empty() && (s == "min") == (sense == "min"))
                .map(|(o, _)| o.as_str())
                .collect::<Vec<_>>()
                .join(",")
        };
        if self.goals.iter().all(|(o, _)| o.is_empty()) {
            return Err("choose at least one objective".into());
        }
        let mut task = self.task.trim().to_string();
        if !task.is_empty() && self.task_four && !task.ends_with(",four") {
            task.push_str(",four");
        }
        Ok(QueryText {
            maximize: pick("max"),
            minimize: pick("min"),
            // all nine ticked is no constraint
            wt: if self.wt.len() == 9 {
                String::new()
            } else {
                self.wt.join(",")
            },
            cuspidal: self.cuspidal.clone(),
            no_cavity: self.no_cavity,
            no_axial_void: self.no_axial_void,
            min,
            max,
            task,
            d3: self.d3.clone(),
            d4: self.d4.clone(),
            r2: self.r2.clone(),
            tolerance: String::new(),
        })
    }
}

/// A core error about a query, as the page says it: without the
/// "invalid design query:" prefix, the objectives by their labels.
pub fn plain_error(e: &ortho3r_core::Error) -> String {
    let text = match e {
        ortho3r_core::Error::InvalidQuery(m) => m.clone(),
        other => other.to_string(),
    };
    humanise(&text)
}

/// `text` with every objective's name replaced by its label (longest names
/// first: `prop_reachable` before `prop2`).
pub fn humanise(text: &str) -> String {
    let mut names: Vec<Objective> = Objective::ALL.to_vec();
    names.sort_by_key(|o| std::cmp::Reverse(o.name().len()));
    let mut out = text.to_string();
    for o in names {
        // whole words only: `margin` inside another word stays
        let mut rebuilt = String::new();
        let mut rest = out.as_str();
        while let Some(i) = rest.find(o.name()) {
            let before = rest[..i].chars().next_back();
            let after = rest[i + o.name().len()..].chars().next();
            let word = |c: Option<char>| c.is_some_and(|c| c.is_alphanumeric() || c == '_');
            rebuilt.push_str(&rest[..i]);
            if word(before) || word(after) || o == Objective::Margin || o == Objective::Length {
                rebuilt.push_str(o.name());
            } else {
                rebuilt.push_str(o.label());
            }
            rest = &rest[i + o.name().len()..];
        }
        rebuilt.push_str(rest);
        out = rebuilt;
    }
    out
}

/// The line over the studio saying which robots it designs: the family's,
/// or those of the robot editor's twists `t` (no WT, no margin; a class
/// held at the neighbours; slower).
pub fn studied_robots(t: &crate::model::robot_edit::Twist) -> String {
    if t.is_family() {
        return "Designs of the orthogonal family (α2 = −90°, α3 = 90°, r3 = 0) over d3, d4, r2."
            .into();
    }
    let short = ortho3r_core::error::short;
    format!(
        "Designs robots with α2 = {}°, α3 = {}°, r3 = {} (the robot editor's) over d3, d4, r2: \
         no topologies WT1–WT9 (the family's classes) and no margin; a class asked for \
         (cuspidal, no cavity, no axial void) must hold at ±0.1 % of each length too. A study \
         takes seconds (the family's a fraction of one).",
        short(t.alpha2),
        short(t.alpha3),
        short(t.r3)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn form() -> DesignForm {
        DesignForm {
            goals: vec![
                ("kinv_mean".into(), "max".into()),
                ("prop4".into(), "max".into()),
                (String::new(), "max".into()),
            ],
            wt: (1..=9).map(|k| format!("WT{k}")).collect(),
            ..DesignForm::default()
        }
    }

    #[test]
    fn the_default_form_is_the_default_study() {
        let t = form().text().unwrap();
        assert_eq!(
            (t.maximize.as_str(), t.minimize.as_str(), t.wt.as_str()),
            ("kinv_mean,prop4", "", "")
        );
        assert!(t.query().is_ok());
    }

    #[test]
    fn what_the_query_would_drop_is_refused() {
        let mut f = form();
        f.wt.clear();
        assert!(f.text().unwrap_err().contains("tick at least one topology"));
        let mut f = form();
        f.bound_min = "0.2".into();
        let e = f.text().unwrap_err();
        assert!(e.contains("choose what the bound 0.2 is on"), "{e}");
        let mut f = form();
        f.bound_on = "prop4".into();
        let e = f.text().unwrap_err();
        assert!(e.contains("4-solution area"), "{e}");
        f.bound_min = "0.2".into();
        assert_eq!(f.text().unwrap().min, vec!["prop4=0.2".to_string()]);
        f.bound_max = "abc".into();
        let e = f.text().unwrap_err();
        assert_eq!(
            e, "the ≤ value of the bound on 4-solution area, 'abc', is not a number",
            "the form's words, not the query syntax"
        );
        f.bound_max = "0,5".into();
        assert_eq!(f.text().unwrap().max, vec!["prop4=0,5".to_string()]);
        let mut f = form();
        for g in &mut f.goals {
            g.0.clear();
        }
        assert!(f.text().unwrap_err().contains("at least one objective"));
    }

    #[test]
    fn a_subset_of_topologies_and_a_task_reach_the_query() {
        let mut f = form();
        f.wt = vec!["WT3".into()];
        f.task = "2,0.2,0.1".into();
        f.task_four = true;
        f.goals[1].1 = "min".into();
        let t = f.text().unwrap();
        assert_eq!(t.wt, "WT3");
        assert_eq!(t.task, "2,0.2,0.1,four");
        assert_eq!(
            (t.maximize.as_str(), t.minimize.as_str()),
            ("kinv_mean", "prop4")
        );
    }

    #[test]
    fn errors_read_as_sentences_with_labels() {
        let e = ortho3r_core::Error::InvalidQuery("kinv_mean is given twice".into());
        assert_eq!(plain_error(&e), "mean K⁻¹ is given twice");
        assert_eq!(
            humanise("prop_reachable >= 0.3, prop2"),
            "reachable area >= 0.3, 2-solution area"
        );
        // `margin` and `length` read as words already; parts of words stay
        assert_eq!(
            humanise("margin >= 0.001 on my_prop4x"),
            "margin >= 0.001 on my_prop4x"
        );
    }
}
