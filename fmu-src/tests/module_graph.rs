//! The modules of fmu-src import each other without a circle: every `crate::<module>` path in
//! `src/*.rs` is an edge, and the graph must be acyclic. A path to a root re-export
//! (`crate::Vr`) would hide its module's edge, so it is refused too.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

type Graph = BTreeMap<String, BTreeSet<String>>;

/// `src` with comments, string and char literals blanked out (a path in them is no import).
fn code_only(src: &str) -> String {
    let s: Vec<char> = src.chars().collect();
    let mut out = String::with_capacity(src.len());
    let mut i = 0;
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    while i < s.len() {
        let c = s[i];
        let next = s.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < s.len() && s[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            i += 2;
            while i < s.len() && !(s[i] == '*' && s.get(i + 1) == Some(&'/')) {
                i += 1;
            }
            i += 2;
        } else if c == 'r'
            && (i == 0 || !ident(s[i - 1]))
            && matches!(next, Some('"' | '#'))
            && s[i + 1..].iter().find(|&&c| c != '#') == Some(&'"')
        {
            // A raw string r#"…"#: it ends at a quote followed by as many hashes.
            let hashes = s[i + 1..].iter().take_while(|&&c| c == '#').count();
            i += 2 + hashes;
            while i < s.len()
                && !(s[i] == '"'
                    && s[i + 1..]
                        .iter()
                        .take(hashes)
                        .filter(|&&c| c == '#')
                        .count()
                        == hashes)
            {
                i += 1;
            }
            i += 1 + hashes;
            out.push_str("\"\"");
        } else if c == '"' {
            i += 1;
            while i < s.len() && s[i] != '"' {
                i += if s[i] == '\\' { 2 } else { 1 };
            }
            i += 1;
            out.push_str("\"\"");
        } else if c == '\'' && next == Some('\\') {
            i += 2;
            while i < s.len() && s[i] != '\'' {
                i += 1;
            }
            i += 1;
            out.push_str("' '");
        } else if c == '\'' && s.get(i + 2) == Some(&'\'') {
            i += 3;
            out.push_str("' '");
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// The first segment of every `crate::` path in `code` (`use crate::{a::X, b}` gives a and b);
/// `$crate::` (a macro's, resolved in the user's crate) is not one.
fn crate_paths(code: &str) -> Vec<String> {
    let ident = |c: char| c.is_alphanumeric() || c == '_';
    let mut found = Vec::new();
    for (at, _) in code.match_indices("crate::") {
        if code[..at]
            .chars()
            .next_back()
            .is_some_and(|c| ident(c) || c == '$')
        {
            continue;
        }
        let rest = code[at + "crate::".len()..].trim_start();
        if let Some(group) = rest.strip_prefix('{') {
            // Top-level items of the group, up to its closing brace.
            let (mut depth, mut item) = (0, String::new());
            for c in group.chars() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        found.push(std::mem::take(&mut item));
                        continue;
                    }
                    _ => {}
                }
                item.push(c);
            }
            found.push(item);
        } else {
            found.push(rest.to_owned());
        }
    }
    found
        .iter()
        .map(|p| {
            p.trim()
                .chars()
                .take_while(|&c| ident(c))
                .collect::<String>()
        })
        .filter(|p| !p.is_empty())
        .collect()
}

/// The module graph of `src/` (lib.rs, the root, excluded: it declares and re-exports them).
fn module_graph(src: &Path) -> Result<Graph, String> {
    let mut files = BTreeMap::new();
    for entry in std::fs::read_dir(src).map_err(|e| e.to_string())? {
        let path = entry.map_err(|e| e.to_string())?.path();
        if path.extension().is_some_and(|e| e == "rs") {
            let name = path.file_stem().unwrap().to_string_lossy().into_owned();
            let text = std::fs::read_to_string(&path).map_err(|e| e.to_string())?;
            files.insert(name, code_only(&text));
        }
    }
    files.remove("lib").ok_or("no src/lib.rs")?;
    let mut graph = Graph::new();
    for (module, code) in &files {
        let edges = graph.entry(module.clone()).or_default();
        for target in crate_paths(code) {
            if !files.contains_key(&target) {
                return Err(format!(
                    "{module}.rs refers to crate::{target}, not a module: name the module it \
                     lives in, so that the edge is visible"
                ));
            }
            if &target != module {
                edges.insert(target);
            }
        }
        // `super::` outside any block of a top-level module is the root, another hidden edge.
        let mut depth = 0i32;
        for (i, c) in code.char_indices() {
            match c {
                '{' => depth += 1,
                '}' => depth -= 1,
                's' if depth == 0 && code[i..].starts_with("super::") => {
                    return Err(format!("{module}.rs uses super:: at its top level"));
                }
                _ => {}
            }
        }
    }
    Ok(graph)
}

/// The modules in an order where each comes after everything it imports, or a circle.
fn topological_order(graph: &Graph) -> Result<Vec<String>, Vec<String>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    fn visit(
        m: &str,
        graph: &Graph,
        marks: &mut BTreeMap<String, Mark>,
        path: &mut Vec<String>,
        order: &mut Vec<String>,
    ) -> Result<(), Vec<String>> {
        match marks.get(m).copied().unwrap_or(Mark::New) {
            Mark::Done => return Ok(()),
            Mark::Open => {
                let from = path.iter().position(|p| p == m).unwrap();
                let mut circle = path[from..].to_vec();
                circle.push(m.to_owned());
                return Err(circle);
            }
            Mark::New => {}
        }
        marks.insert(m.to_owned(), Mark::Open);
        path.push(m.to_owned());
        for next in graph.get(m).into_iter().flatten() {
            visit(next, graph, marks, path, order)?;
        }
        path.pop();
        marks.insert(m.to_owned(), Mark::Done);
        order.push(m.to_owned());
        Ok(())
    }
    let (mut marks, mut order) = (BTreeMap::new(), Vec::new());
    for m in graph.keys() {
        visit(m, graph, &mut marks, &mut Vec::new(), &mut order)?;
    }
    Ok(order)
}

#[test]
fn the_modules_import_each_other_without_a_circle() {
    let graph = module_graph(&Path::new(env!("CARGO_MANIFEST_DIR")).join("src")).unwrap();
    let order = topological_order(&graph).unwrap_or_else(|circle| {
        panic!("import circle: {}", circle.join(" -> "));
    });
    for m in &order {
        let deps: Vec<_> = graph[m].iter().map(String::as_str).collect();
        println!("{m} -> {}", deps.join(", "));
    }
    // The parse sees the imports at all (a parser that found nothing would pass vacuously).
    assert!(graph["abi"].contains("instance") && graph["instance"].contains("state"));
    assert!(
        graph["variables"].contains("units"),
        "an inline crate:: path"
    );
    assert!(graph.len() >= 10, "{graph:?}");
}

#[test]
fn the_old_circle_is_found() {
    let edges = [
        ("instance", "model"),
        ("model", "variables"),
        ("variables", "xml"),
        ("xml", "instance"),
        ("abi", "instance"),
    ];
    let mut graph = Graph::new();
    for (a, b) in edges {
        graph.entry(a.into()).or_default().insert(b.into());
        graph.entry(b.into()).or_default();
    }
    let circle = topological_order(&graph).unwrap_err();
    assert_eq!(circle.first(), circle.last());
    assert_eq!(circle.len(), 5, "{circle:?}");
    graph.get_mut("xml").unwrap().clear();
    assert!(topological_order(&graph).is_ok());
}

#[test]
fn paths_in_comments_strings_and_macros_are_no_imports() {
    let src = r#"
        use crate::{a::X, b::{Y, Z}};
        use crate::c;
        // crate::comment
        /* crate::block */
        let s = "crate::string \" crate::escaped";
        let q = '"'; let t = crate::d::f(q);
        let r = r"crate::raw";
        $crate::macro_path
        notcrate::e
    "#;
    assert_eq!(crate_paths(&code_only(src)), ["a", "b", "c", "d"]);
}
