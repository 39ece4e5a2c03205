//! CSV batch mode (docs/interfaces.md): one row in, one row out, a bad row gets its own
//! error and the others are computed.
//!
//! Rules: the input is read with the `csv` crate (quoted fields, LF / CRLF /
//! CR line ends, a UTF-8 byte-order mark, spaces around fields, `#` comment
//! lines, blank lines skipped). The first row must be the header
//! (`d3,d4,r2` for classify and indices, `d3,d4,r2,x,y,z` for ik, in any
//! letter case). A row with the wrong number of fields (a row of empty
//! fields too), a field that is not a number, bytes that are not UTF-8 or
//! values outside the validated domain gets an error in its own `error`
//! column, naming its row (data rows counted from 1 after the header).
//!
//! Any 3R robot: after the required columns the header may name any of
//! `alpha2`, `alpha3` (degrees) and `r3`, in any order; each row's values
//! are echoed in the same columns at the end of the output row, and a row
//! whose robot is not of the family gets the general analysis (its
//! family-only columns empty).
//!
//! The input is streamed: a reader thread hands rows through a bounded
//! channel; a chunk (full, or whatever came before the input paused for
//! 50 ms) is computed in parallel on all cores (rayon) and written in input
//! order before the next, so memory stays flat on endless input and results
//! appear as they come.

use crate::commands::{degenerate_words, number, Classified};
use crate::general::Twists;
pub use crate::kind::Kind;
use ortho3r_core::indices::indices;
use ortho3r_core::kinematics::ik::solve;
use ortho3r_core::Manipulator;
use rayon::prelude::*;
use std::io::Read;
use std::sync::mpsc::sync_channel;

/// One input row: its number (1 = the first data row after the header;
/// blank and comment lines are not counted) and its raw fields (or why it
/// is unreadable).
struct Row {
    row: u64,
    fields: Result<Vec<String>, String>,
}

/// Reads `file` (`-` = stdin), computes every row and writes the CSV to
/// stdout. Errors: the file cannot be opened, the header is missing or
/// wrong, or the output cannot be written.
pub fn run(file: &str, kind: Kind) -> Result<(), String> {
    let reader: Box<dyn Read + Send> = if file == "-" {
        Box::new(std::io::stdin())
    } else {
        Box::new(std::fs::File::open(file).map_err(|e| format!("cannot read {file}: {e}"))?)
    };
    let mut csv = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(reader);
    let mut record = csv::ByteRecord::new();
    // the header
    let expected = kind.input();
    let mut extras: Vec<&'static str> = Vec::new();
    loop {
        match csv.read_byte_record(&mut record) {
            Ok(true) => {
                let cells: Vec<String> = record
                    .iter()
                    .map(|f| {
                        String::from_utf8_lossy(f)
                            .trim_start_matches('\u{feff}')
                            .trim()
                            .to_lowercase()
                    })
                    .collect();
                if cells.iter().all(|c| c.is_empty()) {
                    continue;
                }
                let n = expected.len();
                let head_ok = cells.len() >= n && cells[..n] == *expected;
                for c in cells.iter().skip(n) {
                    match ["alpha2", "alpha3", "r3"].into_iter().find(|e| e == c) {
                        Some(e) if !extras.contains(&e) => extras.push(e),
                        _ => extras.push(""),
                    }
                }
                if !head_ok || extras.contains(&"") {
                    return Err(format!(
                        "the first row must be the header {} (got \"{}\"); any of alpha2, alpha3, r3 may follow it",
                        expected.join(","),
                        cells.join(",")
                    ));
                }
                break;
            }
            Ok(false) => {
                return Err(format!(
                    "the input is empty: the first row must be the header {}",
                    expected.join(",")
                ))
            }
            Err(e) => return Err(format!("cannot read the CSV input: {e}")),
        }
    }
    let chunk = kind.chunk();
    // rows go one by one through a bounded channel (memory stays flat); the
    // writer computes a chunk when it is full or when the input pauses
    let (tx, rx) = sync_channel::<Row>(4 * chunk);
    let reader = std::thread::spawn(move || -> Result<(), String> {
        let mut row = 0u64;
        loop {
            match csv.read_byte_record(&mut record) {
                Ok(true) => {
                    // a blank line is no row; a row of empty fields is one
                    if record.len() == 1 && record[0].is_empty() {
                        continue;
                    }
                    row += 1;
                    let fields = record
                        .iter()
                        .map(|f| {
                            std::str::from_utf8(f)
                                .map(|s| unquote(s.trim()).to_string())
                                .map_err(|_| "the row is not valid UTF-8 text".to_string())
                        })
                        .collect();
                    if tx.send(Row { row, fields }).is_err() {
                        return Ok(()); // the writer stopped (closed pipe)
                    }
                }
                Ok(false) => break,
                Err(e) => return Err(format!("cannot read the CSV input: {e}")),
            }
        }
        Ok(())
    });
    let stdout = std::io::stdout();
    let mut out = csv::WriterBuilder::new()
        .flexible(true)
        .from_writer(std::io::BufWriter::new(stdout.lock()));
    let write = |out: &mut csv::Writer<_>, cells: &[String]| -> Result<(), String> {
        out.write_record(cells).map_err(write_error)
    };
    let header: Vec<String> = kind
        .header()
        .iter()
        .chain(extras.iter())
        .map(|s| s.to_string())
        .collect();
    write(&mut out, &header)?;
    out.flush().map_err(|e| write_error(e.into()))?;
    let pause = std::time::Duration::from_millis(50);
    while let Ok(first) = rx.recv() {
        let mut rows = vec![first];
        while rows.len() < chunk {
            match rx.recv_timeout(pause) {
                Ok(r) => rows.push(r),
                Err(_) => break, // the input pauses (or ended): compute what came
            }
        }
        let lines: Vec<Vec<String>> = rows.par_iter().map(|r| compute(r, kind, &extras)).collect();
        for l in &lines {
            write(&mut out, l)?;
        }
        out.flush().map_err(|e| write_error(e.into()))?;
    }
    drop(out);
    reader
        .join()
        .map_err(|_| "the CSV reader stopped unexpectedly".to_string())?
}

/// A field quoted after leading spaces (` "2"`), which the reader leaves
/// quoted: the quotes are dropped.
fn unquote(s: &str) -> &str {
    if s.len() >= 2 && s.starts_with('"') && s.ends_with('"') {
        &s[1..s.len() - 1]
    } else {
        s
    }
}

fn write_error(e: csv::Error) -> String {
    match e.kind() {
        csv::ErrorKind::Io(io) if io.kind() == std::io::ErrorKind::BrokenPipe => {
            crate::BROKEN_PIPE.to_string()
        }
        _ => format!("writing the output failed: {e}"),
    }
}

/// The output cells of one row (`extras`: the optional robot columns of
/// the header, echoed at the end).
fn compute(row: &Row, kind: Kind, extras: &[&'static str]) -> Vec<String> {
    let mut cells = compute_row(row, kind, extras);
    let width = kind.header().len();
    if let Ok(f) = &row.fields {
        let n = kind.input().len();
        cells.resize(width, String::new());
        cells.extend((0..extras.len()).map(|k| f.get(n + k).cloned().unwrap_or_default()));
    } else {
        cells.resize(width + extras.len(), String::new());
    }
    cells
}

fn compute_row(row: &Row, kind: Kind, extras: &[&'static str]) -> Vec<String> {
    let names = kind.input();
    let n = names.len();
    let width = kind.header().len();
    let err_col = kind.header().iter().position(|h| *h == "error").unwrap();
    let fail = |echo: &[String], e: String| {
        let mut cells: Vec<String> = (0..n)
            .map(|i| echo.get(i).cloned().unwrap_or_default())
            .collect();
        cells.resize(width, String::new());
        cells[err_col] = format!("row {}: {e}", row.row);
        cells
    };
    let fields = match &row.fields {
        Ok(f) => f,
        Err(e) => return fail(&[], e.clone()),
    };
    if fields.len() != n + extras.len() {
        let all: Vec<&str> = names.iter().chain(extras).copied().collect();
        return fail(
            fields,
            format!(
                "expected {} fields ({}), got {}",
                all.len(),
                all.join(","),
                fields.len()
            ),
        );
    }
    let mut vals = Vec::with_capacity(n);
    for (f, name) in fields.iter().zip(names) {
        match number(name, f) {
            Ok(v) => vals.push(v),
            Err(e) => return fail(fields, e),
        }
    }
    let mut tw = Twists::default();
    for (f, name) in fields[n..].iter().zip(extras) {
        let v = match number(name, f) {
            Ok(v) => v,
            Err(e) => return fail(fields, e),
        };
        match *name {
            "alpha2" => tw.alpha2 = Some(v),
            "alpha3" => tw.alpha3 = Some(v),
            _ => tw.r3 = Some(v),
        }
    }
    if tw.given() {
        match tw.robot(vals[0], vals[1], vals[2]) {
            Ok(r) if r.as_family().is_none() => {
                return crate::general::batch_row(kind, &r, &vals, width, err_col)
                    .unwrap_or_else(|e| fail(fields, e));
            }
            Ok(_) => {}
            Err(e) => return fail(fields, e),
        }
    }
    let man = match Manipulator::new(vals[0], vals[1], vals[2]) {
        Ok(m) => m,
        Err(e) => return fail(fields, e.to_string()),
    };
    let b = |v: bool| if v { "1" } else { "0" }.to_string();
    let mut cells: Vec<String> = vals.iter().map(|&v| crate::commands::short(v)).collect();
    match kind {
        Kind::Classify => {
            let c = Classified::of(man);
            let g = &c.geometry;
            cells.extend([
                c.class.domain.to_string(),
                c.class.wt.label().to_string(),
                g.cusps.to_string(),
                g.nodes.to_string(),
                g.aspects.to_string(),
                b(g.cavity),
                b(g.four_solution_region),
                b(g.generic),
                String::new(),
                c.nearest.surface.label().to_string(),
                c.nearest.distance().to_string(),
                b(c.nearest.near_boundary()),
                c.nearest.offset.to_string(),
                b(g.axial_void),
            ]);
        }
        Kind::Indices => {
            let i = indices(&man);
            let p = i.proportions;
            for v in [
                i.kinv.mean,
                i.kinv.max,
                p.prop4,
                p.prop2,
                p.prop_reachable,
                p.vol4,
                p.vol2,
                p.vol_reachable,
            ] {
                cells.push(v.to_string());
            }
            cells.push(String::new());
        }
        Kind::Ik => match solve(&man, [vals[3], vals[4], vals[5]]) {
            Ok(s) => {
                let sols: Vec<String> = s
                    .solutions
                    .iter()
                    .map(|q| format!("{};{};{}", q[0], q[1], q[2]))
                    .collect();
                let deg: Vec<String> = s.degenerate.iter().map(degenerate_words).collect();
                cells.extend([
                    s.count().to_string(),
                    sols.join("|"),
                    String::new(),
                    deg.join("|"),
                ]);
            }
            Err(e) => return fail(fields, e.to_string()),
        },
    }
    cells
}
