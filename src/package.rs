//! Packaging of `.fmu` files: modelDescription.xml, the binary, resources and
//! generated documentation, zipped as FMI 2.0 §2.3 prescribes.

use railfmu_fmi::xml::{fmt_real, model_description};
use railfmu_fmi::{Causality, ModelInfo, Value};
use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};

fn escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculated parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

/// One row per variable: name, causality, start, unit, display unit, description.
fn variable_rows(info: &ModelInfo) -> impl Iterator<Item = [String; 6]> + '_ {
    info.variables.iter().map(|v| {
        let start = if v.has_start() {
            match &v.start {
                Value::Real(x) => fmt_real(*x),
                Value::Integer(x) => x.to_string(),
                Value::Boolean(x) => x.to_string(),
                Value::String(x) => format!("\"{x}\""),
            }
        } else {
            String::new()
        };
        let unit = v.quantity.map(|q| q.unit().name).unwrap_or("");
        let display = v.quantity.and_then(|q| q.display_unit()).unwrap_or("");
        [v.name.clone(), causality(v.causality).into(), start, unit.into(), display.into(), v.description.into()]
    })
}

/// The variable table of a model in Markdown (the README embeds it).
pub fn variable_table_markdown(info: &ModelInfo) -> String {
    let mut s = String::from("| name | causality | start | unit | display | description |\n|---|---|---|---|---|---|\n");
    for [name, causality, start, unit, display, description] in variable_rows(info) {
        s += &format!("| `{name}` | {causality} | {start} | {unit} | {display} | {description} |\n");
    }
    s
}

/// The variable table of a model in HTML (the FMU's documentation).
pub fn variable_table_html(info: &ModelInfo) -> String {
    let mut s = String::from("<table>\n<tr><th>name</th><th>causality</th><th>start</th><th>unit</th><th>display unit</th><th>description</th></tr>\n");
    for [name, causality, start, unit, display, description] in variable_rows(info) {
        s += &format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&name),
            causality,
            escape(&start),
            escape(&unit),
            escape(&display),
            escape(&description)
        );
    }
    s + "</table>\n"
}

/// `documentation/index.html`.
pub fn documentation_html(info: &ModelInfo) -> String {
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>{id}</title>\n\
         <style>body{{font-family:sans-serif;max-width:60em;margin:auto}}table{{border-collapse:collapse}}\
         td,th{{border:1px solid #bbb;padding:2px 6px;font-size:90%}}</style></head><body>\n\
         <h1>{id}</h1>\n<p>{desc}</p>\n<p>railfmu {ver}, FMI 2.0 co-simulation, GUID <code>{guid}</code>.</p>\n\
         {doc}\n<h2>Variables</h2>\n{table}</body></html>\n",
        id = info.identifier,
        desc = escape(info.description),
        ver = info.version,
        guid = railfmu_fmi::xml::guid(info),
        doc = info.documentation,
        table = variable_table_html(info)
    )
}

/// Writes `<out>/<identifier>.fmu` with `binary` as `binaries/linux64/<identifier>.so`.
pub fn write_fmu(info: &ModelInfo, binary: &Path, out: &Path) -> Result<PathBuf, String> {
    let so = std::fs::read(binary).map_err(|e| format!("cannot read the FMU binary {}: {e}", binary.display()))?;
    std::fs::create_dir_all(out).map_err(|e| format!("cannot create {}: {e}", out.display()))?;
    let path = out.join(format!("{}.fmu", info.identifier));
    let file = File::create(&path).map_err(|e| format!("cannot create {}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let exec = opts.unix_permissions(0o755);
    let mut add = |name: &str, data: &[u8], o| -> Result<(), String> {
        zip.start_file(name, o).map_err(|e| e.to_string())?;
        zip.write_all(data).map_err(|e| e.to_string())
    };
    add("modelDescription.xml", model_description(info).as_bytes(), opts)?;
    add(&format!("binaries/linux64/{}.so", info.identifier), &so, exec)?;
    add("documentation/index.html", documentation_html(info).as_bytes(), opts)?;
    let readme = format!("Run-time data of the {} model. railfmu resolves file names given in its String parameters against this folder.\n", info.identifier);
    add("resources/README.txt", readme.as_bytes(), opts)?;
    for (name, content) in &info.resources {
        add(&format!("resources/{name}"), content.as_bytes(), opts)?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(path)
}
