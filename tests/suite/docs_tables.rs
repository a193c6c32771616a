//! The docs' table of element types is the one the declarations make
//! (`PartKind::markdown_table`): docs/input-format.md holds it between its
//! markers. `UPDATE_DOCS=1 cargo test --test suite docs_tables` rewrites it.

use rotormodes::PartKind;

const BEGIN: &str = "<!-- element table: generated from the declarations (PartKind::markdown_table) -->\n";
const END: &str = "<!-- end of element table -->";

#[test]
fn input_format_element_table_is_the_declared_one() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/input-format.md");
    let text = std::fs::read_to_string(&path).unwrap();
    let a = text.find(BEGIN).expect("docs/input-format.md: the element table's begin marker") + BEGIN.len();
    let b = a + text[a..].find(END).expect("docs/input-format.md: the element table's end marker");
    let table = PartKind::markdown_table();
    if std::env::var_os("UPDATE_DOCS").is_some() {
        std::fs::write(&path, format!("{}{table}{}", &text[..a], &text[b..])).unwrap();
        return;
    }
    assert_eq!(&text[a..b], table, "docs/input-format.md: run UPDATE_DOCS=1 cargo test --test suite docs_tables");
    for t in PartKind::TYPES {
        assert!(table.contains(&format!("| `{t}` |")), "{t}");
    }
}
