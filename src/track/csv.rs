//! The numeric CSV tables the track files use: `#` starts a comment line, blank lines
//! are skipped, the first other line is exactly the header, then rows of finite
//! numbers, each error naming `origin:line`. Track layouts, irregularity records and
//! EN 15302 Δr tables share it.

/// What is wrong with a table, at a line (1-based; 0 when not line-specific).
#[derive(Clone, Debug, PartialEq)]
pub struct RowError {
    pub line: usize,
    pub message: String,
}

/// The rows of a table with `header`, as (line number, values), in file order.
pub fn parse_rows(text: &str, header: &str) -> Result<Vec<(usize, Vec<f64>)>, RowError> {
    let err = |line: usize, message: String| RowError { line, message };
    let columns = header.split(',').count();
    // Spreadsheet programs often write a byte-order mark.
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim())).filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
    let (n, first) = lines.next().ok_or_else(|| err(0, format!("no header line '{header}'")))?;
    if first.replace([' ', '\t'], "") != header {
        return Err(err(n, format!("the header is '{first}', expected '{header}'")));
    }
    let mut rows: Vec<(usize, Vec<f64>)> = Vec::new();
    for (n, line) in lines {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != columns {
            return Err(err(n, format!("expected {columns} comma-separated values, found {}", fields.len())));
        }
        let mut values = Vec::with_capacity(columns);
        for f in fields {
            let v = f.parse::<f64>().map_err(|_| err(n, format!("'{f}' is not a number")))?;
            if !v.is_finite() {
                return Err(err(n, format!("'{f}' is not a finite number")));
            }
            values.push(v);
        }
        rows.push((n, values));
    }
    Ok(rows)
}

/// The rows of a table with `header`, as (line number, values), stations (the first
/// column) strictly increasing; errors name `origin:line`.
pub fn parse_table(text: &str, origin: &str, header: &str) -> Result<Vec<(usize, Vec<f64>)>, String> {
    let rows = parse_rows(text, header).map_err(|e| match e.line {
        0 => format!("{origin}: {}", e.message),
        n => format!("{origin}:{n}: {}", e.message),
    })?;
    for pair in rows.windows(2) {
        let ((_, prev), (n, values)) = (&pair[0], &pair[1]);
        if !(values[0] > prev[0]) {
            return Err(format!("{origin}:{n}: station s = {} does not increase (previous {})", values[0], prev[0]));
        }
    }
    Ok(rows)
}
