//! The committed modelDescription/*.xml must be what the code generates.

use std::path::Path;

#[test]
fn committed_model_descriptions_are_current() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    for info in railfmu::models::all() {
        info.validate().unwrap();
        let path = dir.join(format!("{}.xml", info.identifier));
        let committed = std::fs::read_to_string(&path).unwrap_or_default();
        let generated = railfmu_fmi::xml::model_description(&info);
        assert!(committed == generated, "{} differs from what the code generates: run `cargo xtask model-description` and commit it", path.display());
    }
}

#[test]
fn guids_differ_between_models_and_follow_the_content() {
    let infos = railfmu::models::all();
    let mut guids: Vec<String> = infos.iter().map(railfmu_fmi::xml::guid).collect();
    guids.sort();
    guids.dedup();
    assert_eq!(guids.len(), infos.len());
    let mut changed = infos[0].clone();
    changed.description = "another model";
    assert_ne!(railfmu_fmi::xml::guid(&changed), railfmu_fmi::xml::guid(&infos[0]));
}

#[test]
fn readme_variable_tables_are_current() {
    let readme = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    for info in railfmu::models::all() {
        assert!(
            readme.contains(&railfmu::package::variable_table_markdown(&info)),
            "README.md lacks the current variable table of {}: paste `cargo run --bin railfmu -- variables {}`",
            info.identifier,
            info.identifier
        );
    }
}
