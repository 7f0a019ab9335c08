//! The core's module graph has no cycle: read crates/core/src, find every `crate::…`,
//! `super::…` and `self::…` path outside `#[cfg(test)]` items (unit tests may reach
//! anywhere), and build, for every module with child modules, the graph of its children
//! (an arrow A → B when code in A names B or something in B). Root and `mod.rs`
//! re-exports are followed: `crate::SolveError` is an arrow to `pipeline`, and a path
//! through a re-export is an arrow to both the module named and the one that defines it.
//! Comments and string literals are skipped. `cargo test --test module_graph -- --nocapture`
//! prints the layers (docs/ARCHITECTURE.md draws them).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

type ModPath = Vec<String>;

/// A source tree in memory: module path → the code of its file.
#[derive(Default)]
struct Tree {
    files: BTreeMap<ModPath, String>,
}

#[derive(Debug, Clone, PartialEq)]
enum Tok {
    Ident(String),
    Sep, // ::
    Punct(char),
}

/// Tokens of Rust source without comments, string, byte-string and char literals.
fn tokens(src: &str) -> Vec<Tok> {
    let c: Vec<char> = src.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    while i < c.len() {
        let ch = c[i];
        if ch == '/' && c.get(i + 1) == Some(&'/') {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if ch == '/' && c.get(i + 1) == Some(&'*') {
            let mut depth = 0;
            while i < c.len() {
                if c[i] == '/' && c.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if c[i] == '*' && c.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
        } else if ch == 'r' && matches!(c.get(i + 1), Some('"') | Some('#')) && {
            let mut j = i + 1;
            while c.get(j) == Some(&'#') {
                j += 1;
            }
            c.get(j) == Some(&'"')
        } {
            // raw string r#"…"#
            let mut j = i + 1;
            let mut hashes = 0;
            while c[j] == '#' {
                hashes += 1;
                j += 1;
            }
            j += 1;
            loop {
                if j >= c.len() {
                    break;
                }
                if c[j] == '"' && (0..hashes).all(|h| c.get(j + 1 + h) == Some(&'#')) {
                    j += 1 + hashes;
                    break;
                }
                j += 1;
            }
            i = j;
        } else if ch == '"' {
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    i += 1;
                }
                i += 1;
            }
            i += 1;
        } else if ch == '\'' {
            // a char literal ('x', '\n', '\u{..}') or a lifetime ('a)
            if c.get(i + 1) == Some(&'\\') {
                i += 2;
                while i < c.len() && c[i] != '\'' {
                    i += 1;
                }
                i += 1;
            } else if c.get(i + 2) == Some(&'\'') {
                i += 3;
            } else {
                i += 1;
            }
        } else if ch.is_alphabetic() || ch == '_' {
            let s = i;
            while i < c.len() && (c[i].is_alphanumeric() || c[i] == '_') {
                i += 1;
            }
            out.push(Tok::Ident(c[s..i].iter().collect()));
        } else if ch == ':' && c.get(i + 1) == Some(&':') {
            out.push(Tok::Sep);
            i += 2;
        } else {
            if !ch.is_whitespace() {
                out.push(Tok::Punct(ch));
            }
            i += 1;
        }
    }
    out
}

fn ident(t: Option<&Tok>) -> Option<&str> {
    match t {
        Some(Tok::Ident(s)) => Some(s),
        _ => None,
    }
}

/// A use tree starting at `toks[i]` (the token after a path's first `::`): every path it
/// names, and the index after it.
fn use_tree(toks: &[Tok], mut i: usize) -> (Vec<Vec<String>>, usize) {
    let mut prefix = Vec::new();
    loop {
        match toks.get(i) {
            Some(Tok::Ident(s)) => {
                prefix.push(s.clone());
                i += 1;
                if toks.get(i) == Some(&Tok::Sep) {
                    i += 1;
                    continue;
                }
                if ident(toks.get(i)) == Some("as") {
                    i += 2;
                }
                return (vec![prefix], i);
            }
            Some(Tok::Punct('*')) => return (vec![prefix], i + 1),
            Some(Tok::Punct('{')) => {
                i += 1;
                let mut all = Vec::new();
                while i < toks.len() && toks[i] != Tok::Punct('}') {
                    let (paths, next) = use_tree(toks, i);
                    for p in paths {
                        // `self` in a group names the prefix itself
                        let p: Vec<String> = p.into_iter().filter(|s| s != "self").collect();
                        all.push(prefix.iter().cloned().chain(p).collect());
                    }
                    i = next;
                    if toks.get(i) == Some(&Tok::Punct(',')) {
                        i += 1;
                    } else if toks.get(i) != Some(&Tok::Punct('}')) {
                        i += 1; // not a use tree after all (a struct literal): move on
                    }
                }
                return (all, i + 1);
            }
            _ => return (vec![prefix], i),
        }
    }
}

/// Skip one item starting at `i` (after its attributes): to its `;` or its closing brace.
fn skip_item(toks: &[Tok], mut i: usize) -> usize {
    let mut depth = 0i32;
    while i < toks.len() {
        match toks[i] {
            Tok::Punct('(') | Tok::Punct('[') => depth += 1,
            Tok::Punct(')') | Tok::Punct(']') => depth -= 1,
            Tok::Punct('{') => depth += 1,
            Tok::Punct('}') => {
                depth -= 1;
                if depth == 0 {
                    return i + 1;
                }
            }
            Tok::Punct(';') if depth == 0 => return i + 1,
            _ => {}
        }
        i += 1;
    }
    i
}

/// Skip a bracketed group starting at its opening `(`, `[` or `{`.
fn skip_group(toks: &[Tok], mut i: usize) -> usize {
    let mut depth = 0i32;
    while i < toks.len() {
        match toks[i] {
            Tok::Punct('(') | Tok::Punct('[') | Tok::Punct('{') => depth += 1,
            Tok::Punct(')') | Tok::Punct(']') | Tok::Punct('}') => {
                depth -= 1;
                if depth == 0 {
                    return i + 1;
                }
            }
            _ => {}
        }
        i += 1;
    }
    i
}

fn is_cfg_test(toks: &[Tok], i: usize) -> bool {
    let want = [
        Tok::Punct('#'),
        Tok::Punct('['),
        Tok::Ident("cfg".into()),
        Tok::Punct('('),
        Tok::Ident("test".into()),
        Tok::Punct(')'),
        Tok::Punct(']'),
    ];
    toks.len() >= i + want.len() && toks[i..i + want.len()] == want
}

/// What one file names: absolute paths of its `crate::`/`super::`/`self::` paths (outside
/// test items), and the child modules it declares test-only (`#[cfg(test)] mod x;`).
struct Scan {
    paths: Vec<ModPath>,
    test_children: BTreeSet<String>,
}

fn scan(module: &ModPath, src: &str) -> Scan {
    let toks = tokens(src);
    let mut scan = Scan {
        paths: Vec::new(),
        test_children: BTreeSet::new(),
    };
    // inline modules (`mod x { … }`) change what `self` and `super` mean: (name, depth)
    let mut inline: Vec<(String, i32)> = Vec::new();
    let mut depth = 0i32;
    let mut i = 0;
    while i < toks.len() {
        if is_cfg_test(&toks, i) {
            let mut j = i + 7;
            while toks.get(j) == Some(&Tok::Punct('#')) {
                j = skip_group(&toks, j + 1); // further attributes `#[…]`
            }
            while matches!(ident(toks.get(j)), Some("pub") | Some("crate")) {
                j += 1;
            }
            if toks.get(j) == Some(&Tok::Punct('(')) {
                j = skip_group(&toks, j);
            }
            if let (Some("mod"), Some(name), Some(Tok::Punct(';'))) =
                (ident(toks.get(j)), ident(toks.get(j + 1)), toks.get(j + 2))
            {
                scan.test_children.insert(name.to_string());
            }
            i = skip_item(&toks, j);
            continue;
        }
        match &toks[i] {
            Tok::Punct('{') => depth += 1,
            Tok::Punct('}') => {
                depth -= 1;
                if inline.last().is_some_and(|(_, d)| *d == depth) {
                    inline.pop();
                }
            }
            Tok::Ident(m) if m == "mod" => {
                if let (Some(name), Some(Tok::Punct('{'))) =
                    (ident(toks.get(i + 1)), toks.get(i + 2))
                {
                    inline.push((name.to_string(), depth));
                }
            }
            Tok::Ident(start)
                if matches!(start.as_str(), "crate" | "super" | "self")
                    && toks.get(i + 1) == Some(&Tok::Sep)
                    && (i == 0 || toks[i - 1] != Tok::Sep) =>
            {
                let here: ModPath = module
                    .iter()
                    .cloned()
                    .chain(inline.iter().map(|(n, _)| n.clone()))
                    .collect();
                let mut base: ModPath = match start.as_str() {
                    "crate" => Vec::new(),
                    _ => here.clone(),
                };
                let mut j = i;
                while ident(toks.get(j)) == Some("super") && toks.get(j + 1) == Some(&Tok::Sep) {
                    base.pop();
                    j += 2;
                }
                if j == i {
                    j += 2; // `crate::` or `self::`
                }
                let (paths, next) = use_tree(&toks, j);
                for p in paths {
                    scan.paths.push(base.iter().cloned().chain(p).collect());
                }
                i = next;
                continue;
            }
            _ => {}
        }
        i += 1;
    }
    scan
}

/// The `pub use` re-exports of a module's own file: name → the absolute path it names.
fn reexports(
    module: &ModPath,
    src: &str,
    children: &BTreeSet<String>,
) -> BTreeMap<String, ModPath> {
    let toks = tokens(src);
    let mut out = BTreeMap::new();
    let mut i = 0;
    while i + 2 < toks.len() {
        let mut j = i;
        if ident(toks.get(j)) == Some("pub") {
            j += 1;
            if toks.get(j) == Some(&Tok::Punct('(')) {
                j = skip_group(&toks, j);
            }
            if ident(toks.get(j)) == Some("use") {
                let first = ident(toks.get(j + 1)).unwrap_or("");
                let (base, start): (ModPath, usize) = match first {
                    "crate" => (Vec::new(), j + 3),
                    "self" => (module.clone(), j + 3),
                    "super" => (module[..module.len().saturating_sub(1)].to_vec(), j + 3),
                    m if children.contains(m) => (module.clone(), j + 1),
                    _ => {
                        i += 1;
                        continue;
                    }
                };
                let (paths, next) = use_tree(&toks, start);
                for p in paths {
                    if let Some(name) = p.last() {
                        out.insert(
                            name.clone(),
                            base.iter().cloned().chain(p.clone()).collect(),
                        );
                    }
                }
                i = next;
                continue;
            }
        }
        i += 1;
    }
    out
}

/// A module graph per parent module: parent → (child → children it points to), with one
/// example of each arrow (the file and the path) for the failure message.
type Graphs = BTreeMap<ModPath, BTreeMap<String, BTreeMap<String, String>>>;

fn graphs(tree: &Tree) -> Graphs {
    let children = |m: &ModPath| -> BTreeSet<String> {
        tree.files
            .keys()
            .filter(|k| k.len() == m.len() + 1 && k.starts_with(m))
            .map(|k| k[m.len()].clone())
            .collect()
    };
    let mut test_only: BTreeSet<ModPath> = BTreeSet::new();
    let mut scans = BTreeMap::new();
    for (m, src) in &tree.files {
        let s = scan(m, src);
        for c in &s.test_children {
            test_only.insert(m.iter().cloned().chain([c.clone()]).collect());
        }
        scans.insert(m.clone(), s);
    }
    let live = |m: &ModPath| !(1..=m.len()).any(|k| test_only.contains(&m[..k]));
    let exports: BTreeMap<ModPath, BTreeMap<String, ModPath>> = tree
        .files
        .iter()
        .map(|(m, src)| (m.clone(), reexports(m, src, &children(m))))
        .collect();
    // every module a path walks through, following re-exports
    fn visit(
        path: &[String],
        tree: &Tree,
        exports: &BTreeMap<ModPath, BTreeMap<String, ModPath>>,
        out: &mut Vec<ModPath>,
        guard: usize,
    ) {
        let mut node: ModPath = Vec::new();
        for (k, seg) in path.iter().enumerate() {
            let child: ModPath = node.iter().cloned().chain([seg.clone()]).collect();
            if tree.files.contains_key(&child) {
                node = child;
                out.push(node.clone());
            } else if let Some(target) = exports.get(&node).and_then(|e| e.get(seg)) {
                if guard < 16 {
                    let rest: ModPath = target
                        .iter()
                        .cloned()
                        .chain(path[k + 1..].to_vec())
                        .collect();
                    visit(&rest, tree, exports, out, guard + 1);
                }
                return;
            } else {
                return;
            }
        }
    }
    let mut g: Graphs = BTreeMap::new();
    for (m, s) in &scans {
        if !live(m) {
            continue;
        }
        for p in &s.paths {
            let mut hit = Vec::new();
            visit(p, tree, &exports, &mut hit, 0);
            for q in hit {
                let l = m.iter().zip(&q).take_while(|(a, b)| a == b).count();
                if m.len() > l && q.len() > l {
                    g.entry(m[..l].to_vec())
                        .or_default()
                        .entry(m[l].clone())
                        .or_default()
                        .entry(q[l].clone())
                        .or_insert_with(|| format!("{}: {}", m.join("::"), p.join("::")));
                }
            }
        }
    }
    for m in tree.files.keys() {
        if m.is_empty() || !live(m) {
            continue;
        }
        let parent = m[..m.len() - 1].to_vec();
        g.entry(parent)
            .or_default()
            .entry(m[m.len() - 1].clone())
            .or_default();
    }
    g
}

/// Strongly connected components with more than one node (Tarjan).
fn cycles(edges: &BTreeMap<String, BTreeMap<String, String>>) -> Vec<Vec<String>> {
    struct St<'a> {
        edges: &'a BTreeMap<String, BTreeMap<String, String>>,
        index: BTreeMap<&'a str, usize>,
        low: BTreeMap<&'a str, usize>,
        stack: Vec<&'a str>,
        on: BTreeSet<&'a str>,
        out: Vec<Vec<String>>,
    }
    fn strong<'a>(st: &mut St<'a>, v: &'a str) {
        let n = st.index.len();
        st.index.insert(v, n);
        st.low.insert(v, n);
        st.stack.push(v);
        st.on.insert(v);
        let edges = st.edges;
        for w in edges.get(v).map(|e| e.keys()).into_iter().flatten() {
            let w = w.as_str();
            if !st.index.contains_key(w) {
                strong(st, w);
                let lw = st.low[w];
                let lv = st.low.get_mut(v).unwrap();
                *lv = (*lv).min(lw);
            } else if st.on.contains(w) {
                let iw = st.index[w];
                let lv = st.low.get_mut(v).unwrap();
                *lv = (*lv).min(iw);
            }
        }
        if st.low[v] == st.index[v] {
            let mut comp = Vec::new();
            while let Some(w) = st.stack.pop() {
                st.on.remove(w);
                comp.push(w.to_string());
                if w == v {
                    break;
                }
            }
            if comp.len() > 1 {
                comp.sort();
                st.out.push(comp);
            }
        }
    }
    let mut st = St {
        edges,
        index: BTreeMap::new(),
        low: BTreeMap::new(),
        stack: Vec::new(),
        on: BTreeSet::new(),
        out: Vec::new(),
    };
    for v in edges.keys() {
        if !st.index.contains_key(v.as_str()) {
            strong(&mut st, v);
        }
    }
    st.out
}

/// Layers of an acyclic graph, lowest first: a module's layer is one above the highest
/// it points to.
fn layers(edges: &BTreeMap<String, BTreeMap<String, String>>) -> Vec<Vec<String>> {
    fn level(
        v: &str,
        edges: &BTreeMap<String, BTreeMap<String, String>>,
        memo: &mut BTreeMap<String, usize>,
    ) -> usize {
        if let Some(&l) = memo.get(v) {
            return l;
        }
        memo.insert(v.to_string(), 0);
        let l = edges
            .get(v)
            .map(|e| {
                e.keys()
                    .map(|w| level(w, edges, memo) + 1)
                    .max()
                    .unwrap_or(0)
            })
            .unwrap_or(0);
        memo.insert(v.to_string(), l);
        l
    }
    let mut memo = BTreeMap::new();
    let mut out: Vec<Vec<String>> = Vec::new();
    for v in edges.keys() {
        let l = level(v, edges, &mut memo);
        if out.len() <= l {
            out.resize(l + 1, Vec::new());
        }
        out[l].push(v.clone());
    }
    out
}

fn read_tree(src: &Path) -> Tree {
    fn walk(dir: &Path, module: &ModPath, tree: &mut Tree) {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
            .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
            .map(|e| e.unwrap().path())
            .collect();
        entries.sort();
        for p in entries {
            let name = p.file_stem().unwrap().to_string_lossy().to_string();
            if p.is_dir() {
                let m: ModPath = module.iter().cloned().chain([name.clone()]).collect();
                let own = p.join("mod.rs");
                if own.is_file() {
                    tree.files
                        .insert(m.clone(), std::fs::read_to_string(own).unwrap());
                } else {
                    tree.files.entry(m.clone()).or_default();
                }
                walk(&p, &m, tree);
            } else if p.extension().is_some_and(|e| e == "rs") && name != "mod" {
                let m: ModPath = if module.is_empty() && (name == "lib" || name == "main") {
                    Vec::new()
                } else {
                    module.iter().cloned().chain([name]).collect()
                };
                let text = std::fs::read_to_string(&p).unwrap();
                // `x.rs` beside a folder `x/`: both are module x
                tree.files.entry(m).or_default().push_str(&text);
            }
        }
    }
    let mut tree = Tree::default();
    walk(src, &Vec::new(), &mut tree);
    tree
}

fn describe(
    parent: &ModPath,
    cycle: &[String],
    edges: &BTreeMap<String, BTreeMap<String, String>>,
) -> String {
    let name = if parent.is_empty() {
        "crate".to_string()
    } else {
        parent.join("::")
    };
    let arrows: Vec<String> = cycle
        .iter()
        .flat_map(|a| {
            edges[a]
                .iter()
                .filter(|(b, _)| cycle.contains(b))
                .map(move |(b, why)| format!("  {a} -> {b} ({why})"))
        })
        .collect();
    format!(
        "cycle in {name}: {}\n{}",
        cycle.join(" "),
        arrows.join("\n")
    )
}

#[test]
fn the_core_has_no_module_cycle() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let tree = read_tree(&src);
    let g = graphs(&tree);
    let root = &g[&Vec::new()];
    // not vacuous: the scan sees the pipeline's real arrows
    for (a, b) in [
        ("pipeline", "validate"),
        ("contract", "feature"),
        ("building", "pipeline"),
    ] {
        assert!(
            root[a].contains_key(b),
            "{a} -> {b} not found: {:?}",
            root[a]
        );
    }
    let mut failures = Vec::new();
    for (parent, edges) in &g {
        for c in cycles(edges) {
            failures.push(describe(parent, &c, edges));
        }
    }
    println!("top-level module layers of crates/core/src, lowest first:");
    for (k, layer) in layers(root).iter().enumerate() {
        println!("  {k}: {}", layer.join(", "));
    }
    println!("arrows:");
    for (a, e) in root {
        println!(
            "  {a} -> {}",
            e.keys().cloned().collect::<Vec<_>>().join(", ")
        );
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn a_cyclic_fixture_is_caught_and_test_code_is_not_an_arrow() {
    let mut tree = Tree::default();
    let files: [(&[&str], &str); 6] = [
        (
            &[],
            "pub mod a;\npub mod b;\npub mod c;\npub use b::Thing;\n",
        ),
        (
            &["a"],
            "use crate::Thing; // through the root re-export: a -> b\n\
             // crate::c in a comment is no arrow\n\
             fn f() -> &'static str { \"crate::c\" }\n\
             #[cfg(test)]\nmod tests { use crate::c::X; }\n",
        ),
        (
            &["b"],
            "use crate::{c::Y, a::{self, Z}};\npub struct Thing;\n",
        ),
        (&["c"], "pub struct X;\npub struct Y;\n"),
        (
            &["d"],
            "mod inner { use super::super::a::Z; }\n#[cfg(test)]\nmod e;\n",
        ),
        (&["d", "e"], "use crate::b::Thing;\n"),
    ];
    for (m, src) in files {
        tree.files
            .insert(m.iter().map(|s| s.to_string()).collect(), src.to_string());
    }
    let g = graphs(&tree);
    let root = &g[&Vec::new()];
    assert_eq!(cycles(root), vec![vec!["a".to_string(), "b".to_string()]]);
    assert!(root["a"].contains_key("b") && !root["a"].contains_key("c"));
    assert!(root["b"].contains_key("c"));
    // `super::super` from an inline module of d is the crate root; d::e is test-only
    assert!(root["d"].contains_key("a") && !root["d"].contains_key("b"));
    assert!(!g
        .get(&vec!["d".to_string()])
        .is_some_and(|e| e.contains_key("e")));
    // without a -> b the graph is acyclic: c (and a) lowest, b and d above them
    let mut acyclic = root.clone();
    acyclic.get_mut("a").unwrap().remove("b");
    let l = layers(&acyclic);
    let at = |m: &str| l.iter().position(|x| x.iter().any(|y| y == m)).unwrap();
    assert!(at("c") == 0 && at("b") == 1 && at("d") == 1, "{l:?}");
    assert!(cycles(&acyclic).is_empty());
}
